// graspscope: engine/grasp/grasp.h
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace graspscope {

/// Number of floats in a graspnetAPI grasp row.
inline constexpr int kGraspRowLength = 17;

/// One parallel-jaw grasp in graspnetAPI's convention (reference §2.1–2.2): the columns of
/// `rotation` are the gripper's x (approach), y (closing/width) and z (height) axes in the
/// camera frame; `translation` is the grasp point, the fingertips go `depth` past it along x.
/// Values are doubles because graspnetAPI works on float64 arrays (NMS equality depends on it).
struct Grasp {
  double score = 0.0;
  double width = 0.02;
  double height = 0.02;
  double depth = 0.02;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  double objectId = -1.0;

  /// The 17-float row: score, width, height, depth, rotation (row-major), translation, id.
  std::array<double, kGraspRowLength> toRow() const;
  static Grasp fromRow(const double* row);
};

/// An ordered set of grasps, like graspnetAPI's GraspGroup (an N×17 array).
using GraspGroup = std::vector<Grasp>;

/// The widest grasp a parallel-jaw gripper in this field opens to (GraspNet's is 0.1 m; 0.2 m
/// leaves room for others): wider ones, or widths <= 0, are data errors worth a warning.
inline constexpr double kMaxPlausibleGraspWidth = 0.2;

/// Largest |RᵀR − I| entry and |det R − 1| accepted as a rotation. float32 dumps reach about
/// 1e-6; 1e-4 keeps every honest rounding and refuses matrices that are not rotations.
inline constexpr double kRotationTolerance = 1e-4;

/// Checks N×17 row data: every value finite, each rotation orthonormal with det +1 (within
/// kRotationTolerance). Throws graspscope::Error naming `source`, the row and the problem.
void validateGraspRows(const std::vector<double>& rows, std::size_t count,
                       const std::string& source);

/// `count` N×17 rows (validateGraspRows first) as a GraspGroup: what every reader of
/// GraspGroup arrays (.npy, bundles, numpy) returns.
GraspGroup graspsFromRows(const std::vector<double>& rows, std::size_t count,
                          const std::string& source);

/// The N×17 rows of `grasps`, row-major (graspnetAPI's grasp_group_array).
std::vector<double> graspRows(const GraspGroup& grasps);

/// Indices of `grasps` sorted by score, highest first, in exactly the order grasp_nms's
/// std::sort leaves them (libstdc++ introsort: equal scores end in its order, not input order).
std::vector<std::size_t> orderByScore(const GraspGroup& grasps);

/// Grasp point transformed by a rigid transform (graspnetAPI GraspGroup.transform).
Grasp transformed(const Grasp& g, const Eigen::Matrix4d& transform);

}  // namespace graspscope
