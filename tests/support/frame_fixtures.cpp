// graspscope: tests/support/frame_fixtures.cpp
#include "tests/support/frame_fixtures.h"

#include <fstream>
#include <limits>
#include <ostream>

#include "engine/core/error.h"
#include "engine/image/image.h"
#include "io/formats/atomic_file.h"
#include "io/formats/mat_file.h"
#include "io/formats/npy.h"
#include "io/formats/png_io.h"

namespace graspscope::test {
namespace fs = std::filesystem;

unsigned syntheticDepthMm(int u, int v) {
  if (u == 0 && v == 0) return 0;  // one missing reading, like real sensors
  const bool bump = u >= 20 && u < 30 && v >= 15 && v < 25;
  return bump ? 450u : 500u + static_cast<unsigned>(v);
}

namespace {

io::MatArray matrix(std::vector<std::size_t> dims, std::vector<double> values, io::MatClass cls) {
  io::MatArray a;
  a.dims = std::move(dims);
  a.values = std::move(values);
  a.storedAs = cls;
  return a;
}

void writeMeta(const fs::path& path, const SyntheticFrameSpec& s, bool withPoses, double factor) {
  std::vector<io::MatVariable> vars;
  // MATLAB stores column-major: [[fx,0,cx],[0,fy,cy],[0,0,1]].
  vars.push_back({"intrinsic_matrix",
                  matrix({3, 3}, {s.fx, 0, 0, 0, s.fy, 0, s.cx, s.cy, 1}, io::MatClass::Double)});
  vars.push_back({"factor_depth", matrix({1, 1}, {factor}, io::MatClass::Double)});
  vars.push_back({"cls_indexes", matrix({1, 2}, {1, 5}, io::MatClass::Int64)});
  if (withPoses) {
    std::vector<double> poses(3 * 4 * 2, 0.0);
    for (int k = 0; k < 2; ++k) {
      for (int i = 0; i < 3; ++i)
        poses[i + 3 * i + 12 * k] = 1.0;     // identity rotation
      poses[0 + 3 * 3 + 12 * k] = 0.01 * k;  // translation x
      poses[2 + 3 * 3 + 12 * k] = 0.5;       // translation z
    }
    vars.push_back({"poses", matrix({3, 4, 2}, poses, io::MatClass::Single)});
  }
  io::writeMat(path.string(), vars);
}

}  // namespace

void writeSyntheticFrame(const fs::path& dir, const SyntheticFrameSpec& s) {
  fs::create_directories(dir);
  std::vector<std::uint16_t> depth(static_cast<std::size_t>(s.width) * s.height);
  ImageRgba8 color(s.width, s.height);
  std::vector<std::uint8_t> mask(depth.size());
  for (int v = 0; v < s.height; ++v) {
    for (int u = 0; u < s.width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * s.width + u;
      depth[i] = static_cast<std::uint16_t>(syntheticDepthMm(u, v));
      std::uint8_t* p = color.at(u, v);
      p[0] = static_cast<std::uint8_t>(u * 4);
      p[1] = static_cast<std::uint8_t>(v * 5);
      p[2] = 128;
      p[3] = 255;
      mask[i] = u < s.width / 2 ? 255 : 0;
    }
  }
  io::writePngGray16((dir / "depth.png").string(), s.width, s.height, depth);
  if (s.color) io::writePng((dir / "color.png").string(), color);
  if (s.mask) io::writePngGray8((dir / "workspace_mask.png").string(), s.width, s.height, mask);
  writeMeta(dir / "meta.mat", s, true, s.factorDepth);
}

std::vector<FrameDefect> allFrameDefects() {
  return {
      {"MissingDepth", "", "frame folder has no depth.png"},
      {"Depth8Bit", "depth.png", "8-bit"},
      {"DepthRgb16", "depth.png", "channels"},
      {"DepthFloatNpy", "depth.npy", "float32"},
      {"TruncatedDepthPng", "depth.png", "truncated"},
      {"TruncatedColorPng", "color.png", "truncated"},
      {"NotAPng", "color.png", "not a PNG"},
      {"ColorSizeMismatch", "color.png", "the depth image is 64x48"},
      {"MaskSizeMismatch", "workspace_mask.png", "the depth image is 64x48"},
      {"WrongSizeForIntrinsics", "meta.mat", "do not fit the 32x24 depth image"},
      {"MissingMetaKey", "meta.mat", "has no 'poses'"},
      {"ZeroFactorDepth", "meta.mat", "factor_depth is 0"},
      {"CorruptMeta", "meta.mat", "not a readable MATLAB"},
  };
}

void writeDefectiveFrame(const fs::path& dir, const FrameDefect& d) {
  SyntheticFrameSpec spec;
  writeSyntheticFrame(dir, spec);
  const auto truncate = [&](const char* file) {
    const auto bytes = io::readFileBytes((dir / file).string());
    io::writeFileAtomic((dir / file).string(),
                        std::vector<std::uint8_t>(bytes.begin(), bytes.begin() + bytes.size() / 2));
  };
  if (d.name == "MissingDepth") {
    fs::remove(dir / "depth.png");
  } else if (d.name == "Depth8Bit") {
    io::writePngGray8(
        (dir / "depth.png").string(), spec.width, spec.height,
        std::vector<std::uint8_t>(static_cast<std::size_t>(spec.width) * spec.height, 100));
  } else if (d.name == "DepthRgb16") {
    ImageRgba8 rgb(spec.width, spec.height);
    io::writePng((dir / "depth.png").string(), rgb);  // 8-bit RGB: refused for its channels
  } else if (d.name == "DepthFloatNpy") {
    fs::remove(dir / "depth.png");
    std::vector<float> metres(static_cast<std::size_t>(spec.width) * spec.height, 0.5f);
    io::writeNpy((dir / "depth.npy").string(), io::DType::Float32,
                 {static_cast<std::size_t>(spec.height), static_cast<std::size_t>(spec.width)},
                 metres.data());
  } else if (d.name == "TruncatedDepthPng") {
    truncate("depth.png");
  } else if (d.name == "TruncatedColorPng") {
    truncate("color.png");
  } else if (d.name == "NotAPng") {
    io::writeFileAtomic((dir / "color.png").string(), std::string("this is not an image"));
  } else if (d.name == "ColorSizeMismatch") {
    io::writePng((dir / "color.png").string(), ImageRgba8(32, 24));
  } else if (d.name == "MaskSizeMismatch") {
    io::writePngGray8((dir / "workspace_mask.png").string(), 32, 24,
                      std::vector<std::uint8_t>(32 * 24, 255));
  } else if (d.name == "WrongSizeForIntrinsics") {
    fs::remove(dir / "color.png");
    io::writePngGray16((dir / "depth.png").string(), 32, 24,
                       std::vector<std::uint16_t>(32 * 24, 500));
  } else if (d.name == "MissingMetaKey") {
    writeMeta(dir / "meta.mat", spec, false, spec.factorDepth);
  } else if (d.name == "ZeroFactorDepth") {
    writeMeta(dir / "meta.mat", spec, true, 0.0);
  } else if (d.name == "CorruptMeta") {
    io::writeFileAtomic((dir / "meta.mat").string(), std::string(200, 'x'));
  } else {
    throw Error("unknown defect " + d.name);
  }
}

void PrintTo(const FrameDefect& d, std::ostream* os) {
  *os << d.name;
}

}  // namespace graspscope::test
