// graspscope: engine/geometry/voxel_grid.cpp
#include "engine/geometry/voxel_grid.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace graspscope {
namespace {
std::uint64_t packCell(const Eigen::Vector3i& c) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.x()) & 0x1fffff) << 42) |
         (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.y()) & 0x1fffff) << 21) |
         (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.z()) & 0x1fffff));
}
}  // namespace

std::vector<Eigen::Vector3d> voxelDownSample(const std::vector<Eigen::Vector3d>& points,
                                             double voxelSize) {
  if (points.empty() || !(voxelSize > 0)) return {};
  Eigen::Vector3d lo = points.front();
  for (const auto& p : points)
    lo = lo.cwiseMin(p);
  const Eigen::Vector3d origin = lo - Eigen::Vector3d::Constant(voxelSize) * 0.5;
  struct Acc {
    Eigen::Vector3i index;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int count = 0;
  };
  std::unordered_map<std::uint64_t, std::size_t> slot;
  std::vector<Acc> acc;
  slot.reserve(points.size() / 4);
  for (const auto& p : points) {
    const Eigen::Vector3d ref = (p - origin) / voxelSize;
    const Eigen::Vector3i idx(static_cast<int>(std::floor(ref.x())),
                              static_cast<int>(std::floor(ref.y())),
                              static_cast<int>(std::floor(ref.z())));
    auto [it, inserted] = slot.try_emplace(packCell(idx), acc.size());
    if (inserted) acc.push_back({idx});
    Acc& a = acc[it->second];
    a.sum += p;  // accumulated in input order, like Open3D's AccumulatedPoint
    ++a.count;
  }
  std::sort(acc.begin(), acc.end(), [](const Acc& a, const Acc& b) {
    return std::lexicographical_compare(a.index.data(), a.index.data() + 3, b.index.data(),
                                        b.index.data() + 3);
  });
  std::vector<Eigen::Vector3d> out;
  out.reserve(acc.size());
  for (const auto& a : acc)
    out.push_back(a.sum / static_cast<double>(a.count));
  return out;
}

PointHashGrid::PointHashGrid(const std::vector<Eigen::Vector3d>& points, double cellSize)
    : points_(points), cell_(cellSize) {
  std::vector<std::uint64_t> keys(points_.size());
  for (std::size_t i = 0; i < points_.size(); ++i)
    keys[i] = key(cellOf(points_[i]));
  order_.resize(points_.size());
  std::iota(order_.begin(), order_.end(), 0u);
  std::sort(order_.begin(), order_.end(), [&](std::uint32_t a, std::uint32_t b) {
    return keys[a] != keys[b] ? keys[a] < keys[b] : a < b;
  });
  for (std::uint32_t i = 0; i < order_.size();) {
    std::uint32_t j = i;
    while (j < order_.size() && keys[order_[j]] == keys[order_[i]])
      ++j;
    cells_[keys[order_[i]]] = {i, j};
    i = j;
  }
}

Eigen::Vector3i PointHashGrid::cellOf(const Eigen::Vector3d& p) const {
  return Eigen::Vector3i(static_cast<int>(std::floor(p.x() / cell_)),
                         static_cast<int>(std::floor(p.y() / cell_)),
                         static_cast<int>(std::floor(p.z() / cell_)));
}

std::uint64_t PointHashGrid::key(const Eigen::Vector3i& c) {
  return packCell(c);
}

}  // namespace graspscope
