// graspscope: engine/geometry/voxel_grid.h
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace graspscope {

/// Open3D's voxel_down_sample: one point per occupied voxel, the centroid of its points.
/// Voxels are counted from the cloud's minimum bound shifted by half a voxel (Open3D ≤ 0.16,
/// which the reference fixtures were produced with). Output is sorted by voxel index, so it
/// is deterministic (Open3D's own order is that of a hash map).
std::vector<Eigen::Vector3d> voxelDownSample(const std::vector<Eigen::Vector3d>& points,
                                             double voxelSize);

/// A uniform hash grid over points for box queries.
class PointHashGrid {
 public:
  PointHashGrid(const std::vector<Eigen::Vector3d>& points, double cellSize);
  /// Calls f(index) for every point whose cell overlaps the box [lo, hi] (a superset of the
  /// points inside; the caller tests each point exactly).
  template <class F>
  void forEachCandidate(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, F f) const {
    const Eigen::Vector3i a = cellOf(lo), b = cellOf(hi);
    for (int x = a.x(); x <= b.x(); ++x)
      for (int y = a.y(); y <= b.y(); ++y)
        for (int z = a.z(); z <= b.z(); ++z) {
          const auto it = cells_.find(key({x, y, z}));
          if (it == cells_.end()) continue;
          for (std::uint32_t i = it->second.first; i < it->second.second; ++i)
            f(order_[i]);
        }
  }
  const std::vector<Eigen::Vector3d>& points() const { return points_; }

 private:
  Eigen::Vector3i cellOf(const Eigen::Vector3d& p) const;
  static std::uint64_t key(const Eigen::Vector3i& c);
  std::vector<Eigen::Vector3d> points_;
  double cell_;
  std::vector<std::uint32_t> order_;  ///< point indices grouped by cell
  std::unordered_map<std::uint64_t, std::pair<std::uint32_t, std::uint32_t>>
      cells_;  ///< ranges in order_
};

}  // namespace graspscope
