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

namespace {

// The fast path's pair test: exactly suppresses(), but decides most pairs without sqrt/acos.
// Both functions are monotonic, so outside a thin band around each threshold the comparison
// of the squared distance (or of the trace) already has the reference's answer; inside the
// band the reference's own expression is evaluated.
class FastPairTest {
 public:
  explicit FastPairTest(const NmsThresholds& t)
      : t_(t),
        t2lo_(t.translation * t.translation * (1 - 1e-9)),
        t2hi_(t.translation * t.translation * (1 + 1e-9)),
        cosLo_(std::cos(t.rotation) - 1e-9),
        cosHi_(std::cos(t.rotation) + 1e-9) {}

  bool operator()(const Grasp& a, const Grasp& b) const {
    double d2 = 0.0;
    for (int k = 0; k < 3; ++k) {
      const double d = a.translation[k] - b.translation[k];
      d2 += d * d;
    }
    if (!(d2 < t2hi_)) return false;  // also a NaN distance, as suppresses() decides it
    if (d2 > t2lo_ && !(std::sqrt(d2) < t_.translation)) return false;
    double trace = 0.0;
    for (int i = 0; i < 3; ++i) {
      double row = 0.0;
      for (int k = 0; k < 3; ++k)
        row += a.rotation(i, k) * b.rotation(i, k);
      trace += row;
    }
    trace = std::clamp(trace, -1.0, 3.0);
    const double c = 0.5 * (trace - 1.0);  // cos of the angle; the angle < r ⟺ c > cos r
    if (c <= cosLo_) return false;
    if (c >= cosHi_ && t_.rotation < 3.14159) return true;
    return std::acos(c) < t_.rotation;
  }

 private:
  NmsThresholds t_;
  double t2lo_, t2hi_, cosLo_, cosHi_;
};

}  // namespace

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
  // Cells, each with the ranks (positions in score order) of its grasps, ascending.
  std::unordered_map<std::uint64_t, std::uint32_t> cellIndex;
  std::vector<Eigen::Vector3i> cellCoords;
  std::vector<std::vector<std::uint32_t>> members;
  std::vector<std::uint32_t> cellOfRank(n);
  for (std::size_t r = 0; r < n; ++r) {
    const Eigen::Vector3i c = cellOf(grasps[order[r]].translation);
    auto [it, inserted] = cellIndex.try_emplace(key(c), static_cast<std::uint32_t>(members.size()));
    if (inserted) {
      members.emplace_back();
      cellCoords.push_back(c);
    }
    members[it->second].push_back(static_cast<std::uint32_t>(r));
    cellOfRank[r] = it->second;
  }
  // Occupied neighbours of each cell, found once.
  std::vector<std::vector<std::uint32_t>> neighbours(members.size());
  for (std::size_t c = 0; c < members.size(); ++c)
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          auto it = cellIndex.find(key(cellCoords[c] + Eigen::Vector3i(dx, dy, dz)));
          if (it != cellIndex.end()) neighbours[c].push_back(it->second);
        }
  const FastPairTest test(t);
  std::vector<bool> removed(n, false);
  std::vector<std::size_t> kept;
  for (std::size_t r = 0; r < n; ++r) {
    if (removed[r]) continue;
    kept.push_back(order[r]);
    const Grasp& g = grasps[order[r]];
    for (std::uint32_t c : neighbours[cellOfRank[r]]) {
      const auto& m = members[c];
      for (auto it = std::upper_bound(m.begin(), m.end(), static_cast<std::uint32_t>(r));
           it != m.end(); ++it)
        if (!removed[*it] && test(g, grasps[order[*it]])) removed[*it] = true;
    }
  }
  return kept;
}

long nmsSuppressor(const GraspGroup& grasps, const std::vector<std::size_t>& kept, std::size_t row,
                   const NmsThresholds& t) {
  if (std::find(kept.begin(), kept.end(), row) != kept.end()) return -1;
  // Kept grasps sweep in score order, so the first kept one ahead of `row` that is close
  // enough is the one that marked it removed.
  const std::vector<std::size_t> order = orderByScore(grasps);
  std::vector<bool> isKept(grasps.size(), false);
  for (std::size_t k : kept)
    isKept[k] = true;
  for (std::size_t r = 0; r < order.size() && order[r] != row; ++r)
    if (isKept[order[r]] && suppresses(grasps[order[r]], grasps[row], t))
      return static_cast<long>(order[r]);
  return -1;
}

}  // namespace graspscope
