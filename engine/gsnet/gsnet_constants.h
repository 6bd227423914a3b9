// graspscope: engine/gsnet/gsnet_constants.h — GSNet's fixed sizes and thresholds (reference §6.1).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "engine/grasp/grasp_grid.h"

namespace graspscope::gsnet {

/// Grasps per (view) cell: 12 in-plane angles × 4 depths, flattened as a·4 + d.
inline constexpr int kGraspsPerView = kNumAngles * kNumDepths;
/// Label floats per grasp point: 300 views × 48 grasps.
inline constexpr int kGraspsPerPoint = kNumViews * kGraspsPerView;

/// Seeds kept by furthest point sampling (M_POINT).
inline constexpr int kNumSeeds = 1024;
/// Points fed to the network (--num_point).
inline constexpr int kNumInputPoints = 15000;
/// Sparse-convolution voxel edge in metres (--voxel_size).
inline constexpr float kVoxelSize = 0.005f;
/// A point is graspable when its regressed graspness exceeds this (compared in float32, as
/// torch compares a float32 tensor with a Python scalar).
inline constexpr float kGraspnessThreshold = 0.1f;
/// Largest gripper opening in metres; wider labels are dropped, decoded widths clamped.
inline constexpr float kGraspMaxWidth = 0.1f;
/// Friction coefficient up to which a label grasp counts towards view graspness.
inline constexpr float kViewFrictionThreshold = 0.6f;

/// GSNet's 300 template views: the Fibonacci lattice in float64 cast to float32 (reference §2.4),
/// computed once.
const std::vector<Eigen::Vector3f>& templateViews();

}  // namespace graspscope::gsnet
