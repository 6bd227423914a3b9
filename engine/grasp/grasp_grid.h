// graspscope: engine/grasp/grasp_grid.h — GraspNet's label grid: 300 approach views, 12
// in-plane angles, 4 depths (reference §2.4).
#pragma once

#include <Eigen/Core>
#include <vector>

namespace graspscope {

inline constexpr int kNumViews = 300;
inline constexpr int kNumAngles = 12;
inline constexpr int kNumDepths = 4;

/// How the Fibonacci views are computed. graspnetAPI evaluates in float32 throughout;
/// GSNet (graspness_implementation) in float64, then casts to float32. The two differ by up
/// to 7.4e-5 in x, so each consumer must use its own.
enum class ViewPrecision { GraspNetApiFloat32, Float64 };

/// The Fibonacci lattice of n views on the unit sphere, φ = (√5 − 1)/2:
/// z_i = (2i + 1)/n − 1, x_i = √(1 − z_i²)·cos(2π·i·φ), y_i = √(1 − z_i²)·sin(2π·i·φ).
/// View 0 is the one closest to −z.
std::vector<Eigen::Vector3f> generateViews(int n = kNumViews,
                                           ViewPrecision precision = ViewPrecision::Float64);

/// graspnetAPI's batch_viewpoint_params_to_matrix for one grasp: x = towards/|towards|,
/// y = (−x_y, x_x, 0) normalised (or (0, 1, 0) when that is zero), z = x × y, then an in-plane
/// rotation about x by `angle`; the result is rounded to float32 like the reference.
/// Labels pass towards = −view (the gripper approaches from the view point).
Eigen::Matrix3f viewpointToMatrix(const Eigen::Vector3d& towards, double angle);

/// In-plane angle of angle bin k: k·π/12 (half a turn: a parallel gripper is symmetric).
inline double angleOfBin(int k) {
  return k * 3.14159265358979323846 / kNumAngles;
}
/// Depth of depth bin d: (d + 1)·0.01 m.
inline double depthOfBin(int d) {
  return 0.01 * (d + 1);
}

}  // namespace graspscope
