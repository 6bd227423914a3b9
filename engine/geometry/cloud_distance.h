// graspscope: engine/geometry/cloud_distance.h — how far one point set lies from another, to
// tell whether points were sampled from a cloud (a prediction bundle from its frame).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace graspscope {

/// Distances from each query point to its nearest point of a cloud, summarised.
struct CloudDistance {
  std::size_t count = 0;       ///< query points measured
  double median = 0;           ///< metres
  double max = 0;              ///< metres
  double withinTolerance = 1;  ///< fraction of query points closer than the tolerance
};

/// Summarises |queries[i] − cloud[nearest[i]]| (nearest[i] from a k-d tree over `cloud`; a
/// negative index, an empty tree's answer, counts as infinitely far).
CloudDistance summariseNearestDistances(const std::vector<Eigen::Vector3f>& queries,
                                        const std::vector<Eigen::Vector3f>& cloud,
                                        const std::vector<int>& nearest, double tolerance);

/// Summarises distances from query points to a cloud (+infinity: none measured, or beyond a
/// radius), counting those closer than `tolerance`.
CloudDistance summariseDistances(std::vector<double> distances, double tolerance);

/// For each query, the distance to its nearest cloud point when one is closer than `radius`,
/// else +infinity. One pass over the cloud through a hash of the queries' cells: a few thousand
/// grasp centres cost one read of a 300k-point frame, where a k-d tree over the frame costs
/// four times the rest of loading the grasps.
std::vector<double> distancesWithin(const std::vector<Eigen::Vector3f>& queries,
                                    const std::vector<Eigen::Vector3f>& cloud, double radius);

/// Points sampled from a cloud coincide with its points up to float rounding; a bundle of
/// another frame, camera or scene leaves most of its points millimetres to metres away. 1 mm is
/// a fifth of GSNet's 5 mm voxel, and 1 % of strays lets a few points past a differing mask.
constexpr double kSampledPointTolerance = 0.001;
constexpr double kSampledPointFraction = 0.99;

/// True when `d` says the queries were sampled from the cloud (see kSampledPointTolerance).
inline bool looksSampledFrom(const CloudDistance& d) {
  return d.withinTolerance >= kSampledPointFraction;
}

/// A grasp's centre (its translation) lies on the object it closes on, so grasps of this cloud
/// have their centres within a couple of centimetres of its points, apart from grasps on
/// surfaces the camera does not see. Grasps of another scene or frame float beside it.
constexpr double kGraspCentreTolerance = 0.02;
/// Below this share of centres within kGraspCentreTolerance the grasps are refused (the
/// shared collision fixture, grasps at and near the real frame's surface points: 84.8 %; the
/// same grasps 30 cm off: 27.3 %) ...
constexpr double kGraspCentreFraction = 0.4;
/// ... and below this one they are drawn with a warning (random poses around the scene: 51 %).
constexpr double kGraspCentreWarnFraction = 0.7;

/// True when `d` (grasp centres against a cloud) says the grasps belong to the cloud.
inline bool looksPlacedOn(const CloudDistance& d) {
  return d.count == 0 || d.withinTolerance >= kGraspCentreFraction;
}

}  // namespace graspscope
