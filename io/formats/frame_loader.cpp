// graspscope: io/formats/frame_loader.cpp
#include "io/formats/frame_loader.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "engine/core/error.h"
#include "io/formats/mat_file.h"
#include "io/formats/npy.h"
#include "io/formats/png_io.h"

namespace graspscope::io {
namespace fs = std::filesystem;
namespace {

std::string size(int w, int h) {
  return std::to_string(w) + "x" + std::to_string(h);
}

void readDepth(const std::string& path, RgbdFrame& frame) {
  if (fs::path(path).extension() == ".npy") {
    const NpyArray a = readNpy(path);
    if (a.shape.size() != 2)
      throw Error(path, "depth array is " + a.describe() + "; expected (H, W) uint16 millimetres");
    if (a.dtype != DType::UInt16)
      throw Error(path, "depth is " + std::string(dtypeName(a.dtype)) +
                            "; graspscope expects uint16 depth in millimetres (for metres in "
                            "float, save (depth * 1000).astype(np.uint16))");
    frame.height = static_cast<int>(a.shape[0]);
    frame.width = static_cast<int>(a.shape[1]);
    frame.depth.resize(a.count());
    std::memcpy(frame.depth.data(), a.bytes.data(), a.bytes.size());
    return;
  }
  PngImage png = readPng(path);
  if (png.channels != 1) {
    throw Error(path, "depth image has " + std::to_string(png.channels) +
                          " channels; depth must be a single-channel 16-bit PNG");
  }
  if (png.bitDepth != 16) {
    throw Error(path, "depth image is " + std::to_string(png.bitDepth) +
                          "-bit; GraspNet depth must be a 16-bit PNG in millimetres (uint16)");
  }
  frame.width = png.width;
  frame.height = png.height;
  frame.depth = std::move(png.data16);
}

template <class Out>
void readSingleChannel(const std::string& path, const RgbdFrame& frame, const char* what,
                       std::vector<Out>& out) {
  const PngImage png = readPng(path);
  if (png.width != frame.width || png.height != frame.height) {
    throw Error(path, std::string(what) + " is " + size(png.width, png.height) +
                          " but the depth image is " + size(frame.width, frame.height));
  }
  if (png.channels != 1 && png.channels != 2) {
    throw Error(path, std::string(what) + " has " + std::to_string(png.channels) +
                          " channels; expected a single-channel image");
  }
  const std::size_t n = frame.pixelCount();
  out.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t k = i * png.channels;
    out[i] = png.bitDepth == 16 ? static_cast<Out>(png.data16[k]) : static_cast<Out>(png.data8[k]);
  }
}

}  // namespace

void readColor(const std::string& path, RgbdFrame& frame) {
  const PngImage png = readPng(path);
  if (png.width != frame.width || png.height != frame.height) {
    throw Error(path, "colour image is " + size(png.width, png.height) +
                          " but the depth image is " + size(frame.width, frame.height));
  }
  const std::size_t n = frame.pixelCount();
  frame.color.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto sample = [&](int c) -> std::uint8_t {
      const int ch = png.channels >= 3 ? c : 0;  // grey images replicate their one channel
      const std::size_t k = i * png.channels + ch;
      return png.bitDepth == 16 ? static_cast<std::uint8_t>(png.data16[k] >> 8) : png.data8[k];
    };
    frame.color[i] = {sample(0), sample(1), sample(2)};
  }
}

void readMeta(const std::string& path, RgbdFrame& frame) {
  const MatFile mat(path);
  const char* keys[] = {"intrinsic_matrix", "factor_depth", "cls_indexes", "poses"};
  for (const char* key : keys) {
    if (!mat.has(key)) {
      throw Error(path, std::string("has no '") + key +
                            "' (a GraspNet meta .mat holds intrinsic_matrix, factor_depth, "
                            "cls_indexes and poses)");
    }
  }
  const MatArray k = mat.get("intrinsic_matrix");
  if (k.dims.size() != 2 || k.dims[0] != 3 || k.dims[1] != 3)
    throw Error(path, "intrinsic_matrix is " + k.describe() + "; expected 3x3");
  frame.intrinsics.fx = k.at(0, 0);
  frame.intrinsics.fy = k.at(1, 1);
  frame.intrinsics.cx = k.at(0, 2);
  frame.intrinsics.cy = k.at(1, 2);

  const MatArray factor = mat.get("factor_depth");
  if (factor.count() != 1)
    throw Error(path, "factor_depth is " + factor.describe() + "; expected a scalar");
  frame.factorDepth = factor.values[0];
  if (!(frame.factorDepth > 0) || !std::isfinite(frame.factorDepth)) {
    std::ostringstream os;
    os << "factor_depth is " << frame.factorDepth
       << "; it must be positive (GraspNet uses 1000: depth in millimetres)";
    throw Error(path, os.str());
  }

  const MatArray cls = mat.get("cls_indexes");
  frame.clsIndexes.clear();
  for (double v : cls.values)
    frame.clsIndexes.push_back(static_cast<int>(std::lround(v)));
  const MatArray poses = mat.get("poses");
  const std::size_t count = poses.dims.size() >= 3 ? poses.dims[2] : (poses.count() ? 1 : 0);
  // The values must fill the declared 3x4xK: a variable whose dimensions say 3x4x1 but whose
  // values matio could not convert (none) was read past its end (fuzz_mat, UBSan).
  if ((poses.count() || count) && (poses.dims.size() < 2 || poses.dims[0] != 3 ||
                                   poses.dims[1] != 4 || poses.count() != 12 * count)) {
    throw Error(path, "poses is " + poses.describe() + " with " + std::to_string(poses.count()) +
                          " values; expected 3x4xK");
  }
  if (count != frame.clsIndexes.size()) {
    throw Error(path, "poses holds " + std::to_string(count) + " poses but cls_indexes " +
                          std::to_string(frame.clsIndexes.size()) + " ids");
  }
  frame.poses.resize(count);
  for (std::size_t o = 0; o < count; ++o)
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c)
        frame.poses[o](r, c) = poses.at(r, c, o);
}

RgbdFrame loadFrame(const FrameFiles& files) {
  RgbdFrame frame;
  frame.source = files.depth;
  readDepth(files.depth, frame);
  readMeta(files.meta, frame);
  frame.intrinsics.width = frame.width;
  frame.intrinsics.height = frame.height;
  if (!files.color.empty()) readColor(files.color, frame);
  if (!files.mask.empty()) readSingleChannel(files.mask, frame, "workspace mask", frame.mask);
  if (!files.label.empty()) readSingleChannel(files.label, frame, "label image", frame.label);
  frame.source = fs::path(files.depth).parent_path().string();
  // Messages about intrinsics vs image size name the meta file, where the intrinsics live.
  try {
    validateFrame(frame);
  } catch (const Error& e) {
    std::string why = e.what();
    const std::string prefix = frame.source + ": ";
    if (why.rfind(prefix, 0) == 0) why = why.substr(prefix.size());
    throw Error(files.meta, why);
  }
  return frame;
}

FrameFiles frameFolderFiles(const std::string& folder, bool useWorkspaceMask) {
  const fs::path dir(folder);
  if (!fs::exists(dir)) throw Error(folder, "no such file or folder");
  if (!fs::is_directory(dir)) throw Error(folder, "is not a folder");
  FrameFiles f;
  const auto pick = [&](std::initializer_list<const char*> names) -> std::string {
    for (const char* n : names)
      if (fs::exists(dir / n)) return (dir / n).string();
    return {};
  };
  f.depth = pick({"depth.png", "depth.npy"});
  f.meta = pick({"meta.mat"});
  f.color = pick({"color.png", "rgb.png"});
  if (useWorkspaceMask) f.mask = pick({"workspace_mask.png"});
  if (f.depth.empty()) throw Error(folder, "frame folder has no depth.png (or depth.npy)");
  if (f.meta.empty()) throw Error(folder, "frame folder has no meta.mat");
  return f;
}

bool isFrameFolder(const std::string& folder) {
  const fs::path dir(folder);
  return fs::is_directory(dir) &&
         (fs::exists(dir / "depth.png") || fs::exists(dir / "depth.npy")) &&
         fs::exists(dir / "meta.mat");
}

}  // namespace graspscope::io
