// graspscope: engine/geometry/cloud_distance.cpp
#include "engine/geometry/cloud_distance.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>

namespace graspscope {

CloudDistance summariseDistances(std::vector<double> dist, double tolerance) {
  CloudDistance d;
  d.count = dist.size();
  if (dist.empty()) return d;
  const auto within =
      std::count_if(dist.begin(), dist.end(), [&](double v) { return v < tolerance; });
  d.withinTolerance = double(within) / double(dist.size());
  const auto mid = dist.begin() + static_cast<std::ptrdiff_t>(dist.size() / 2);
  std::nth_element(dist.begin(), mid, dist.end());
  d.median = *mid;
  d.max = *std::max_element(dist.begin(), dist.end());
  return d;
}

CloudDistance summariseNearestDistances(const std::vector<Eigen::Vector3f>& queries,
                                        const std::vector<Eigen::Vector3f>& cloud,
                                        const std::vector<int>& nearest, double tolerance) {
  std::vector<double> dist(queries.size(), std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < queries.size() && i < nearest.size(); ++i) {
    const int k = nearest[i];
    if (k < 0 || static_cast<std::size_t>(k) >= cloud.size()) continue;
    dist[i] =
        (queries[i].cast<double>() - cloud[static_cast<std::size_t>(k)].cast<double>()).norm();
  }
  return summariseDistances(std::move(dist), tolerance);
}

namespace {

// Cells of side `radius`, indices packed 21 bits per axis. A point closer than `radius` to a
// query lies in the query's cell or one of its 26 neighbours.
struct CellGrid {
  double inverse;
  static constexpr std::int64_t kOffset = 1 << 20;
  bool cellOf(const Eigen::Vector3f& p, Eigen::Array3i& c) const {
    for (int a = 0; a < 3; ++a) {
      const double v = std::floor(double(p[a]) * inverse);
      if (!(v > -double(kOffset) + 2 && v < double(kOffset) - 2)) return false;  // NaN or far
      c[a] = static_cast<int>(v);
    }
    return true;
  }
  static std::int64_t key(const Eigen::Array3i& c) {
    return ((std::int64_t(c[0]) + kOffset) << 42) | ((std::int64_t(c[1]) + kOffset) << 21) |
           (std::int64_t(c[2]) + kOffset);
  }
};

}  // namespace

std::vector<double> distancesWithin(const std::vector<Eigen::Vector3f>& queries,
                                    const std::vector<Eigen::Vector3f>& cloud, double radius) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> best(queries.size(), inf);
  if (queries.empty() || !(radius > 0)) return best;
  const CellGrid grid{1.0 / radius};
  // Each query is listed in its cell and the 26 around it, so a cloud point looks up one cell.
  std::unordered_map<std::int64_t, std::vector<int>> near;
  near.reserve(queries.size() * 27);
  for (std::size_t q = 0; q < queries.size(); ++q) {
    Eigen::Array3i c;
    if (!grid.cellOf(queries[q], c)) continue;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz)
          near[CellGrid::key(c + Eigen::Array3i(dx, dy, dz))].push_back(static_cast<int>(q));
  }
  for (const Eigen::Vector3f& p : cloud) {
    Eigen::Array3i c;
    if (!grid.cellOf(p, c)) continue;
    const auto it = near.find(CellGrid::key(c));
    if (it == near.end()) continue;
    for (const int q : it->second) {
      // The same expression as the k-d tree path's, so a share never differs by rounding.
      const double d = (queries[std::size_t(q)].cast<double>() - p.cast<double>()).norm();
      if (d < radius && d < best[std::size_t(q)]) best[std::size_t(q)] = d;
    }
  }
  return best;
}

}  // namespace graspscope
