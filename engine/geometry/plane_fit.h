// graspscope: engine/geometry/plane_fit.h
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace graspscope {

/// A plane n·x + d = 0 with unit normal n.
struct Plane {
  Eigen::Vector3f normal{0, 0, 1};
  float offset = 0;  ///< d
  float signedDistance(const Eigen::Vector3f& p) const { return normal.dot(p) + offset; }
};

/// Options of the dominant-plane search.
struct PlaneFitOptions {
  float inlierDistance = 0.01f;  ///< metres
  int iterations = 300;
  std::size_t sampleSize = 6000;   ///< points drawn (deterministically) from the cloud
  float minInlierFraction = 0.2f;  ///< below this, there is no dominant plane
  std::uint64_t seed = 7;
};

/// The dominant plane of a cloud (a table top under clutter) by RANSAC on a fixed-seed
/// subsample, refined by least squares on its inliers; nullopt when no plane holds at least
/// minInlierFraction of the points. Deterministic for a given cloud and options.
std::optional<Plane> fitDominantPlane(const std::vector<Eigen::Vector3f>& points,
                                      const PlaneFitOptions& options = {});

}  // namespace graspscope
