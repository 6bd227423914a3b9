// graspscope: io/dataset/capture_import.cpp
#include "io/dataset/capture_import.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "engine/core/error.h"
#include "io/dataset/dataset_frames.h"
#include "io/formats/npy.h"
#include "io/formats/png_io.h"

namespace graspscope::io {
namespace fs = std::filesystem;

CaptureDepth readCaptureDepth(const std::string& path, double unitsPerMetre) {
  if (!(unitsPerMetre > 0) || !std::isfinite(unitsPerMetre))
    throw Error(
        "--depth-scale must be a positive number of depth units per metre (1000 for "
        "millimetres)");
  std::vector<double> raw;
  CaptureDepth d;
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
  if (ext == ".npy") {
    const NpyArray a = readNpy(path);
    if (a.shape.size() != 2 || a.shape[0] == 0 || a.shape[1] == 0)
      throw Error(path, "depth array is " + a.describe() + "; expected (H, W)");
    if (a.dtype == DType::Bool)
      throw Error(path, "depth array is bool; expected unsigned integers or floats");
    d.height = static_cast<int>(a.shape[0]);
    d.width = static_cast<int>(a.shape[1]);
    raw = a.toDouble();
  } else {
    const PngImage png = readPng(path);
    if (png.channels != 1)
      throw Error(path, "depth image has " + std::to_string(png.channels) +
                            " channels; depth must be a single-channel 16-bit PNG (a colour "
                            "rendering of depth cannot be read back)");
    if (png.bitDepth != 16)
      throw Error(path, "depth image is " + std::to_string(png.bitDepth) +
                            "-bit; depth must be a 16-bit PNG (8 bits cannot hold it)");
    d.width = png.width;
    d.height = png.height;
    raw.assign(png.data16.begin(), png.data16.end());
  }
  d.millimetres.resize(raw.size());
  std::vector<double> readings;
  readings.reserve(raw.size());
  const double toMm = 1000.0 / unitsPerMetre;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const double v = raw[i];
    if (!std::isfinite(v) || v == 0) continue;
    const double mm = std::round(v * toMm);
    if (mm < 0 || mm > 65535) {
      ++d.outOfRange;
      continue;
    }
    d.millimetres[i] = static_cast<std::uint16_t>(mm);
    if (mm > 0) readings.push_back(mm / 1000.0);
  }
  if (readings.empty()) throw Error(path, "has no depth readings (every pixel is 0 or invalid)");
  std::nth_element(readings.begin(), readings.begin() + static_cast<long>(readings.size() / 2),
                   readings.end());
  d.medianMetres = readings[readings.size() / 2];
  return d;
}

CaptureSceneWriter::CaptureSceneWriter(const GraspNetLayout& layout, int scene,
                                       const std::string& camera)
    : layout_(layout), scene_(scene), camera_(camera) {
  const std::string sceneDir = layout.sceneDir(scene);
  createdScene_ = !fs::exists(sceneDir);
  lock_ = std::make_unique<FolderLock>(sceneDir);
  if (fs::exists(cameraDir()))
    throw Error(cameraDir(),
                "exists already: import into another --scene or --camera (or "
                "remove this folder first)");
  staging_ = (fs::path(sceneDir) / ("." + camera + ".importing")).string();
  fs::remove_all(staging_);  // an interrupted import's; the lock says no other is running
  fs::create_directories(staging_);
}

CaptureSceneWriter::~CaptureSceneWriter() {
  if (finished_) return;
  std::error_code ec;
  if (!staging_.empty()) fs::remove_all(staging_, ec);
  lock_.reset();
  if (createdScene_ && fs::is_empty(layout_.sceneDir(scene_), ec))
    fs::remove(layout_.sceneDir(scene_), ec);
}

std::string CaptureSceneWriter::staged(const std::string& path) const {
  return staging_ + path.substr(cameraDir().size());
}

void CaptureSceneWriter::writeFrame(int f, const RgbdFrame& frame,
                                    const std::vector<std::uint8_t>& mask) {
  ImageRgba8 rgb(frame.width, frame.height);
  for (std::size_t i = 0; i < frame.pixelCount(); ++i) {
    const Rgb8 c = frame.color.empty() ? Rgb8{0, 0, 0} : frame.color[i];
    rgb.pixels[4 * i] = c.r;
    rgb.pixels[4 * i + 1] = c.g;
    rgb.pixels[4 * i + 2] = c.b;
    rgb.pixels[4 * i + 3] = 255;
  }
  writePng(staged(layout_.rgbPath(scene_, camera_, f)), rgb);
  writePngGray16(staged(layout_.depthPath(scene_, camera_, f)), frame.width, frame.height,
                 frame.depth);
  writeMeta(staged(layout_.metaPath(scene_, camera_, f)), frame.intrinsics, frame.factorDepth, {},
            {});
  writePngGray8(staged(layout_.workspaceMaskPath(scene_, camera_, f)), frame.width, frame.height,
                mask);
}

void CaptureSceneWriter::finish(const PinholeIntrinsics& k,
                                const std::vector<Eigen::Matrix4d>& cameraPoses,
                                const Eigen::Matrix4d& cam0ToTable) {
  writeCamK(staged(layout_.camKPath(scene_, camera_)), k);
  writeTransforms(staged(layout_.cameraPosesPath(scene_, camera_)), cameraPoses);
  writeTransform(staged(layout_.cam0WrtTablePath(scene_, camera_)), cam0ToTable);
  fs::rename(staging_, cameraDir());
  finished_ = true;
}

}  // namespace graspscope::io
