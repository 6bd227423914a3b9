// graspscope: engine/frame/rgbd_frame.h
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/camera/pinhole.h"
#include "engine/cloud/point_cloud.h"

namespace graspscope {

/// One RGB-D frame with GraspNet-1Billion's metadata (reference §1.2), all images row-major.
struct RgbdFrame {
  std::string source;  ///< Folder or file it came from, for messages.
  int width = 0, height = 0;
  std::vector<std::uint16_t> depth;  ///< Raw sensor units; metres = depth / factorDepth.
  double factorDepth = 1000.0;
  std::vector<Rgb8> color;           ///< Empty or width·height.
  std::vector<std::uint8_t> mask;    ///< Empty or width·height; non-zero = inside the workspace.
  std::vector<std::uint16_t> label;  ///< Empty or width·height; 0 = background, v = model id + 1.
  PinholeIntrinsics intrinsics;
  std::vector<int> clsIndexes;                     ///< 1-based object ids, in the order of `poses`.
  std::vector<Eigen::Matrix<double, 3, 4>> poses;  ///< Object (model) frame → this camera.

  std::size_t pixelCount() const { return static_cast<std::size_t>(width) * height; }
};

/// A back-projected frame: the cloud and, per point, the row-major pixel index it came from.
struct BackProjection {
  PointCloud cloud;
  std::vector<std::int32_t> pixelIndex;
};

/// Back-projects exactly as GraspNet's create_point_cloud_from_depth_image (reference §1.8):
/// z = depth / factorDepth, x = (u − cx)·z / fx, y = (v − cy)·z / fy, computed in double and
/// stored as float; points kept where depth > 0 (and the mask, when present), in row-major
/// pixel order. Colours come from the colour image; fields "depth" (z, metres), "height" and,
/// with a label image, the categorical "label" (object id + 1, 0 = background).
BackProjection backProject(const RgbdFrame& frame);

/// Throws graspscope::Error naming frame.source when image sizes, intrinsics or depth scale
/// do not fit together (wrong image size for the intrinsics, factor_depth ≤ 0, ...).
void validateFrame(const RgbdFrame& frame);

}  // namespace graspscope
