// graspscope: app/session/import_capture_request.h — `graspscope import-capture`'s request for
// every caller: a user's RGB-D capture (one frame, or a sequence with camera poses) becomes one
// camera of a GraspNet scene, ready for pose annotation.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "engine/frame/capture_workspace.h"

namespace graspscope::app {

struct ImportCaptureRequest {
  std::vector<std::string> colors;  ///< 8-bit PNGs, one per frame
  std::vector<std::string> depths;  ///< 16-bit PNGs or .npy, in the order of `colors`
  std::string intrinsics;           ///< .json, a meta .mat or a camK .npy
  /// Depth units per metre (1000: millimetres); unset: the intrinsics file's factor_depth or
  /// depth_scale, else 1000.
  std::optional<double> depthScale;
  std::string dataset;  ///< root (created if missing)
  int scene = -1;       ///< 0–9999
  std::string camera = "realsense";
  std::string cameraPoses;  ///< (N, 4, 4) .npy, camera i → world; needed for N > 1
  CaptureWorkspaceOptions workspace;
};

struct ImportCaptureResult {
  std::string cameraDir;
  int frames = 0, width = 0, height = 0;
  PinholeIntrinsics intrinsics;
  double depthScale = 0;
  CaptureWorkspace firstFrame;  ///< the support plane and table frame (mask emptied)
  double meanMaskFraction = 0;  ///< of the pixels, over the frames
  std::size_t outOfRange = 0;   ///< depth readings dropped (beyond uint16 millimetres)
  int warnings = 0;
  double seconds = 0;
};

/// Checks the request (sizes of every image against each other and the intrinsics, the depth
/// scale, the camera poses: one rigid transform per frame), finds the support plane in the
/// first frame, then writes scenes/scene_NNNN/CAMERA/ whole or not at all. Throws
/// graspscope::Error naming the option or file and the problem.
ImportCaptureResult importCapture(const ImportCaptureRequest& request);

}  // namespace graspscope::app
