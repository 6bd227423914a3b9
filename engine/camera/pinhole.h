// graspscope: engine/camera/pinhole.h
#pragma once

namespace graspscope {

/// Pinhole intrinsics in OpenCV/GraspNet convention: pixel (u, v) = (column, row) with
/// u = fx·x/z + cx and v = fy·y/z + cy, so integer (u, v) is the pixel a depth value came from.
struct PinholeIntrinsics {
  double fx = 0, fy = 0, cx = 0, cy = 0;
  int width = 0, height = 0;
  friend bool operator==(const PinholeIntrinsics&, const PinholeIntrinsics&) = default;
};

/// GraspNet-1Billion's nominal intrinsics (graspnetAPI utils.get_camera_intrinsic), 1280×720.
PinholeIntrinsics kinectIntrinsics();
PinholeIntrinsics realsenseIntrinsics();

}  // namespace graspscope
