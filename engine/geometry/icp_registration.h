// graspscope: engine/geometry/icp_registration.h — point-to-plane ICP of a model's surface onto
// a captured cloud, seeded from a user's pose (the annotation tool's "snap").
#pragma once

#include <Eigen/Core>
#include <vector>

namespace graspscope {

/// How the registration runs. The correspondence distance shrinks from `startDistance` to
/// `finalDistance` over the first half of the iterations: a coarse pull first, then a tight fit.
struct IcpOptions {
  int maxIterations = 40;
  float startDistance = 0.02f;   ///< m
  float finalDistance = 0.006f;  ///< m; fitness and RMSE are measured at this distance
  double convergence = 1e-7;     ///< stop when an update moves less (rad + m)
};

/// What the registration found.
struct IcpResult {
  Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();  ///< model → camera after the snap
  double fitness = 0;  ///< share of the visible model points with a match within finalDistance
  double rmse = 0;     ///< of those matches' point-to-point distances (m)
  int iterations = 0;
  std::size_t visiblePoints = 0, matches = 0;
};

/// The target: a captured cloud in the camera frame with a unit normal per point (zero where
/// unknown: such points are not matched).
struct IcpTarget {
  std::vector<Eigen::Vector3f> points, normals;
};

/// Point-to-plane ICP (Gauss-Newton on the linearised rotation, as Open3D's
/// TransformationEstimationPointToPlane) of `modelPoints`/`modelNormals` (model frame) posed by
/// `initial` (model → camera) onto `target`. Only model points facing the camera (at the origin)
/// take part, re-chosen every iteration, so the far side of the model is not pulled onto the
/// near side of the cloud. Each step turns about the model's centre (a symmetric model's free
/// turn then moves nothing), lightly damped, and is held to 3° and 5 mm. Deterministic.
IcpResult registerPointToPlane(const std::vector<Eigen::Vector3f>& modelPoints,
                               const std::vector<Eigen::Vector3f>& modelNormals,
                               const IcpTarget& target, const Eigen::Matrix4d& initial,
                               const IcpOptions& options = {});

}  // namespace graspscope
