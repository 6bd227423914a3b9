// graspscope: engine/grasp/grasp_nms.cpp
#include "engine/grasp/grasp_nms.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace graspscope {

double graspTranslationDistance(const Grasp& a, const Grasp& b) {
  // ((0 + dx²) + dy²) + dz², d = current − other: the order of grasp_nms.cpp.
  double s = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double d = a.translation[k] - b.translation[k];
    s += d * d;
  }
  return std::sqrt(s);
}

double graspRotationDistance(const Grasp& a, const Grasp& b) {
  // trace(Ra·Rbᵀ) as three row dot products, each accumulated from 0, then summed in order.
  double trace = 0.0;
  for (int i = 0; i < 3; ++i) {
    double row = 0.0;
    for (int k = 0; k < 3; ++k)
      row += a.rotation(i, k) * b.rotation(i, k);
    trace += row;
  }
  trace = std::clamp(trace, -1.0, 3.0);
  return std::acos(0.5 * (trace - 1.0));
}

namespace {
bool suppresses(const Grasp& kept, const Grasp& other, const NmsThresholds& t) {
  return graspTranslationDistance(kept, other) < t.translation &&
         graspRotationDistance(kept, other) < t.rotation;
}
}  // namespace

std::vector<std::size_t> graspNmsReference(const GraspGroup& grasps, const NmsThresholds& t) {
  const std::vector<std::size_t> order = orderByScore(grasps);
  std::vector<bool> removed(order.size(), false);
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < order.size(); ++i) {
    if (removed[i]) continue;
    kept.push_back(order[i]);
    for (std::size_t j = i + 1; j < order.size(); ++j)
      if (!removed[j] && suppresses(grasps[order[i]], grasps[order[j]], t)) removed[j] = true;
  }
  return kept;
}

std::vector<std::size_t> graspNms(const GraspGroup& grasps, const NmsThresholds& t) {
  const std::vector<std::size_t> order = orderByScore(grasps);
  const std::size_t n = order.size();
  if (n == 0) return {};
  if (!(t.translation > 0)) return graspNmsReference(grasps, t);  // nothing to hash on
  // Cells of the translation threshold: every pair closer than it lies in adjacent cells.
  const auto cellOf = [&](const Eigen::Vector3d& p) {
    return Eigen::Vector3i(static_cast<int>(std::floor(p.x() / t.translation)),
                           static_cast<int>(std::floor(p.y() / t.translation)),
                           static_cast<int>(std::floor(p.z() / t.translation)));
  };
  const auto key = [](const Eigen::Vector3i& c) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.x()) & 0x1fffff) << 42) |
           (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.y()) & 0x1fffff) << 21) |
           (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.z()) & 0x1fffff));
  };
  // Cell → ranks (positions in score order) of its grasps, ascending.
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells;
  cells.reserve(n);
  std::vector<Eigen::Vector3i> cellOfRank(n);
  for (std::size_t r = 0; r < n; ++r) {
    cellOfRank[r] = cellOf(grasps[order[r]].translation);
    cells[key(cellOfRank[r])].push_back(static_cast<std::uint32_t>(r));
  }
  std::vector<bool> removed(n, false);
  std::vector<std::size_t> kept;
  for (std::size_t r = 0; r < n; ++r) {
    if (removed[r]) continue;
    kept.push_back(order[r]);
    const Grasp& g = grasps[order[r]];
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          auto it = cells.find(key(cellOfRank[r] + Eigen::Vector3i(dx, dy, dz)));
          if (it == cells.end()) continue;
          for (std::uint32_t other : it->second)
            if (other > r && !removed[other] && suppresses(g, grasps[order[other]], t))
              removed[other] = true;
        }
  }
  return kept;
}

}  // namespace graspscope
