// graspscope: engine/geometry/cloud_distance.cpp
#include "engine/geometry/cloud_distance.h"

#include <algorithm>
#include <limits>

namespace graspscope {

CloudDistance summariseNearestDistances(const std::vector<Eigen::Vector3f>& queries,
                                        const std::vector<Eigen::Vector3f>& cloud,
                                        const std::vector<int>& nearest, double tolerance) {
  CloudDistance d;
  d.count = queries.size();
  if (queries.empty()) return d;
  std::vector<double> dist(queries.size(), std::numeric_limits<double>::infinity());
  std::size_t within = 0;
  for (std::size_t i = 0; i < queries.size() && i < nearest.size(); ++i) {
    const int k = nearest[i];
    if (k < 0 || static_cast<std::size_t>(k) >= cloud.size()) continue;
    dist[i] =
        (queries[i].cast<double>() - cloud[static_cast<std::size_t>(k)].cast<double>()).norm();
    if (dist[i] < tolerance) ++within;
  }
  d.withinTolerance = double(within) / double(queries.size());
  const auto mid = dist.begin() + static_cast<std::ptrdiff_t>(dist.size() / 2);
  std::nth_element(dist.begin(), mid, dist.end());
  d.median = *mid;
  d.max = *std::max_element(dist.begin(), dist.end());
  return d;
}

}  // namespace graspscope
