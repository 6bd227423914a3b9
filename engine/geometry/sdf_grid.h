// graspscope: engine/geometry/sdf_grid.h — a signed distance field sampled on a regular grid,
// the content of dex-net's textured.sdf (negative inside, metres).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace graspscope {

/// Values on an nx × ny × nz grid of cell size `resolution`; cell (i, j, k) sits at
/// origin + resolution·(i, j, k) in the object frame. Stored x fastest, then y, then z, the
/// order of the file.
struct SdfGrid {
  Eigen::Vector3i dims = Eigen::Vector3i::Zero();
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  double resolution = 0;
  std::vector<double> values;

  std::size_t index(int i, int j, int k) const {
    return static_cast<std::size_t>(i) +
           static_cast<std::size_t>(dims.x()) *
               (static_cast<std::size_t>(j) +
                static_cast<std::size_t>(dims.y()) * static_cast<std::size_t>(k));
  }
  double at(int i, int j, int k) const { return values[index(i, j, k)]; }
  std::size_t size() const {
    return static_cast<std::size_t>(dims.x()) * static_cast<std::size_t>(dims.y()) *
           static_cast<std::size_t>(dims.z());
  }
};

}  // namespace graspscope
