// graspscope: app/session/import_capture_request.cpp
#include "app/session/import_capture_request.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "engine/core/error.h"
#include "engine/core/log.h"
#include "engine/core/progress.h"
#include "io/dataset/capture_import.h"
#include "io/dataset/graspnet_layout.h"
#include "io/formats/atomic_file.h"
#include "io/formats/frame_loader.h"
#include "io/formats/intrinsics_file.h"

namespace graspscope::app {
namespace {

std::string fmt(double v, int digits = 3) {
  std::ostringstream os;
  os.precision(digits);
  os << v;
  return os.str();
}

double angleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180.0 / M_PI;
}

// Camera i → camera 0 for every frame, from the user's camera → world poses.
std::vector<Eigen::Matrix4d> relativePoses(const ImportCaptureRequest& q, std::size_t frames) {
  if (q.cameraPoses.empty()) {
    if (frames > 1)
      throw Error("--camera-poses: a sequence of " + std::to_string(frames) +
                  " frames needs each frame's camera pose (an (N, 4, 4) .npy, camera to world)");
    return {Eigen::Matrix4d::Identity()};
  }
  const auto poses = io::readTransforms(q.cameraPoses);
  if (poses.size() != frames)
    throw Error(q.cameraPoses, "holds " + std::to_string(poses.size()) + " camera poses for " +
                                   std::to_string(frames) + " frames");
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const Eigen::Matrix3d r = poses[i].topLeftCorner<3, 3>();
    const bool finite = poses[i].allFinite();
    const bool rigid =
        finite && (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-4 &&
        r.determinant() > 0 &&
        (poses[i].row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() < 1e-9;
    if (!rigid)
      throw Error(q.cameraPoses, "pose " + std::to_string(i) +
                                     " is not a rigid transform (a rotation, a translation and "
                                     "a last row 0 0 0 1)");
  }
  std::vector<Eigen::Matrix4d> relative;
  const Eigen::Matrix4d first = poses.front().inverse();
  for (const auto& p : poses)
    relative.push_back(first * p);
  return relative;
}

// One frame of the capture in GraspNet's terms: depth in mm (factor_depth 1000), colour,
// the intrinsics; checked against them.
RgbdFrame loadCaptureFrame(const ImportCaptureRequest& q, std::size_t i, const PinholeIntrinsics& k,
                           double scale, ImportCaptureResult& r) {
  io::CaptureDepth d = io::readCaptureDepth(q.depths[i], scale);
  r.outOfRange += d.outOfRange;
  RgbdFrame f;
  f.source = q.depths[i];
  f.width = d.width;
  f.height = d.height;
  f.depth = std::move(d.millimetres);
  f.factorDepth = 1000;
  f.intrinsics = k;
  f.intrinsics.width = f.width;
  f.intrinsics.height = f.height;
  io::readColor(q.colors[i], f);
  if ((k.width && k.width != f.width) || (k.height && k.height != f.height))
    throw Error(q.intrinsics, "is for " + std::to_string(k.width) + "x" + std::to_string(k.height) +
                                  " images but " + q.depths[i] + " is " + std::to_string(f.width) +
                                  "x" + std::to_string(f.height));
  try {
    validateFrame(f);
  } catch (const Error& e) {  // the intrinsics are what does not fit: name their file
    std::string why = e.what();
    const std::string prefix = f.source + ": ";
    if (why.rfind(prefix, 0) == 0) why = why.substr(prefix.size());
    throw Error(q.intrinsics, why + " (" + q.depths[i] + ")");
  }
  if (i == 0 && (d.medianMetres < 0.1 || d.medianMetres > 5)) {
    Log::warn(q.depths[i] + ": the median depth is " + fmt(d.medianMetres) + " m with a depth " +
              "scale of " + fmt(scale, 6) + " units per metre: is --depth-scale right?");
    ++r.warnings;
  }
  return f;
}

}  // namespace

ImportCaptureResult importCapture(const ImportCaptureRequest& q) {
  const auto t0 = std::chrono::steady_clock::now();
  if (q.dataset.empty()) throw Error("import-capture needs --dataset ROOT");
  if (q.scene < 0 || q.scene > 9999)
    throw Error("--scene " + std::to_string(q.scene) + ": a scene id is 0-9999");
  const auto& cameras = io::graspNetCameras();
  if (std::find(cameras.begin(), cameras.end(), q.camera) == cameras.end())
    throw Error("--camera " + q.camera + ": GraspNet's cameras are kinect and realsense");
  if (q.colors.empty() || q.depths.empty())
    throw Error("import-capture needs --color and --depth (one of each per frame)");
  if (q.colors.size() != q.depths.size())
    throw Error("--color is given " + std::to_string(q.colors.size()) + " times but --depth " +
                std::to_string(q.depths.size()) + ": give one of each per frame, in order");
  if (q.colors.size() > 9999) throw Error("a scene holds at most 9999 frames");
  if (q.intrinsics.empty())
    throw Error("import-capture needs --intrinsics K.json|meta.mat|camK.npy");
  for (const auto* list : {&q.colors, &q.depths})
    for (const auto& p : *list)
      io::requireFile(p);
  const io::IntrinsicsFile intr = io::readIntrinsicsFile(q.intrinsics);
  ImportCaptureResult r;
  double scale = 1000;
  if (q.depthScale) {
    scale = *q.depthScale;
    if (!(scale > 0) || !std::isfinite(scale))
      throw Error("--depth-scale " + fmt(scale) +
                  ": must be a positive number of depth units per metre (1000 for millimetres)");
    if (intr.depthScale && *intr.depthScale != scale) {
      Log::warn(q.intrinsics + " says the depth scale is " + fmt(*intr.depthScale, 6) +
                "; --depth-scale " + fmt(scale, 6) + " is used");
      ++r.warnings;
    }
  } else if (intr.depthScale) {
    scale = *intr.depthScale;
    if (!(scale > 0) || !std::isfinite(scale))
      throw Error(q.intrinsics, "gives a depth scale of " + fmt(scale) + "; give --depth-scale");
  }
  const std::vector<Eigen::Matrix4d> poses = relativePoses(q, q.colors.size());
  const io::GraspNetLayout layout(q.dataset);
  if (std::filesystem::exists(layout.cameraDir(q.scene, q.camera)))
    throw Error(layout.cameraDir(q.scene, q.camera),
                "exists already: import into another --scene or --camera (or remove this folder "
                "first)");

  // Everything the first frame can be refused for is checked before a byte is written.
  RgbdFrame first = loadCaptureFrame(q, 0, intr.intrinsics, scale, r);
  CaptureWorkspace ws = findCaptureWorkspace(first, q.workspace);
  if (first.width != 1280 || first.height != 720)
    Log::info(q.depths[0] + ": " + std::to_string(first.width) + "x" +
              std::to_string(first.height) +
              "; graspscope reads any size, but graspnet-baseline's and GSNet's data code "
              "assume 1280x720 (CameraInfo(1280.0, 720.0, ...))");

  io::CaptureSceneWriter writer(layout, q.scene, q.camera);
  Progress progress("frames imported", q.colors.size());
  double maskSum = 0;
  for (std::size_t i = 0; i < q.colors.size(); ++i) {
    RgbdFrame f = i == 0 ? std::move(first) : loadCaptureFrame(q, i, intr.intrinsics, scale, r);
    if (f.width != r.width && i > 0)
      throw Error(q.depths[i], "is " + std::to_string(f.width) + "x" + std::to_string(f.height) +
                                   " but the first frame is " + std::to_string(r.width) + "x" +
                                   std::to_string(r.height));
    if (i == 0) {
      r.width = f.width;
      r.height = f.height;
    }
    const Eigen::Matrix4d toTable = ws.cameraToTable * poses[i];
    std::vector<std::uint8_t> mask =
        i == 0 ? std::move(ws.mask) : captureWorkspaceMask(f, toTable, ws, q.workspace);
    if (i > 0) {
      // The table this frame sees must be where its camera pose puts the first frame's.
      try {
        const CaptureWorkspace own = findCaptureWorkspace(f, q.workspace);
        const Eigen::Vector3d zPosed = toTable.inverse().block<3, 1>(0, 2);
        const double tilt = angleDeg(own.plane.normal.cast<double>(), zPosed);
        // The camera's height over the table: its own plane's against the posed table's.
        const double shift = std::abs(own.cameraHeight - toTable(2, 3));
        if (tilt > 3 || shift > 0.01) {
          Log::warn(q.depths[i] + ": the table seen here is " + fmt(tilt) + " deg and " +
                    fmt(shift * 1000) + " mm off where --camera-poses puts it: is pose " +
                    std::to_string(i) + " right (camera to world, the frames in order)?");
          ++r.warnings;
        }
      } catch (const Error&) {
        Log::warn(q.depths[i] + ": no support plane of its own to check its camera pose against");
        ++r.warnings;
      }
    }
    std::size_t kept = 0;
    for (std::uint8_t m : mask)
      kept += m ? 1 : 0;
    maskSum += static_cast<double>(kept) / static_cast<double>(mask.size());
    writer.writeFrame(static_cast<int>(i), f, mask);
    progress.advance();
  }
  progress.finish();
  PinholeIntrinsics k = intr.intrinsics;
  k.width = r.width;
  k.height = r.height;
  writer.finish(k, poses, ws.cameraToTable);
  if (r.outOfRange) {
    Log::warn(std::to_string(r.outOfRange) +
              " depth readings lay beyond 65.535 m (or below 0) and were dropped: is "
              "--depth-scale right?");
    ++r.warnings;
  }
  r.cameraDir = writer.cameraDir();
  r.frames = static_cast<int>(q.colors.size());
  r.intrinsics = k;
  r.depthScale = scale;
  r.firstFrame = std::move(ws);
  r.firstFrame.mask.clear();
  r.meanMaskFraction = maskSum / static_cast<double>(r.frames);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace graspscope::app
