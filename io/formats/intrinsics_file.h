// graspscope: io/formats/intrinsics_file.h — a camera's intrinsics as users keep them: a JSON
// file (fx/fy/cx/cy, or a 3×3 K as OpenCV and ROS camera_info write it), a GraspNet meta .mat
// or a camK.npy.
#pragma once

#include <optional>
#include <string>

#include "engine/camera/pinhole.h"

namespace graspscope::io {

/// What an intrinsics file says.
struct IntrinsicsFile {
  PinholeIntrinsics intrinsics;      ///< width/height 0 where the file gives no size
  std::optional<double> depthScale;  ///< a meta.mat's factor_depth, a JSON "depth_scale"
};

/// Reads `path` by its extension:
/// - .json: {"fx", "fy", "cx", "cy"} or a 3×3 matrix under "K", "k", "camera_matrix",
///   "intrinsic_matrix" (nested rows, or nine numbers row by row; an object with "data" as
///   OpenCV's YAML-to-JSON writes it), optional "width"/"height" and "depth_scale" (units per
///   metre);
/// - .mat: intrinsic_matrix and factor_depth (GraspNet's meta);
/// - .npy: a (3, 3) matrix (camK.npy).
/// Throws graspscope::Error naming the file when it is missing, unreadable, or holds no
/// pinhole matrix (skew, a last row other than 0 0 1, a focal length that is not positive).
IntrinsicsFile readIntrinsicsFile(const std::string& path);

/// The JSON form from text (errors name `source`).
IntrinsicsFile parseIntrinsicsJson(const std::string& text, const std::string& source);

}  // namespace graspscope::io
