// graspscope: tests/engine/geometry/cloud_distance_test.cpp — distances within a radius equal a
// brute force search, and their summary equals the k-d tree's.
#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "engine/geometry/cloud_distance.h"
#include "engine/geometry/kd_tree.h"

namespace graspscope {
namespace {

std::vector<Eigen::Vector3f> randomPoints(std::mt19937& rng, std::size_t n, float half) {
  std::uniform_real_distribution<float> u(-half, half);
  std::vector<Eigen::Vector3f> p(n);
  for (auto& v : p)
    v = {u(rng), u(rng), u(rng) + 0.5f};
  return p;
}

TEST(CloudDistance, DistancesWithinARadiusEqualABruteForceSearch) {
  std::mt19937 rng(7);
  const auto cloud = randomPoints(rng, 3000, 0.2f);
  auto queries = randomPoints(rng, 400, 0.25f);
  queries.push_back({std::numeric_limits<float>::quiet_NaN(), 0, 0});  // never near anything
  queries.push_back({-0.21f, 0.f, 0.5f});  // across the cell boundary at 0 of a negative cell
  const double radius = 0.02;
  const std::vector<double> got = distancesWithin(queries, cloud, radius);
  ASSERT_EQ(got.size(), queries.size());
  std::size_t finite = 0;
  for (std::size_t q = 0; q < queries.size(); ++q) {
    double want = std::numeric_limits<double>::infinity();
    for (const auto& p : cloud) {
      const double d = (queries[q].cast<double>() - p.cast<double>()).norm();
      if (d < radius && d < want) want = d;
    }
    EXPECT_EQ(got[q], want) << "query " << q;
    finite += std::isfinite(got[q]) ? 1 : 0;
  }
  // Both kinds occur, or the comparison says little.
  EXPECT_GT(finite, queries.size() / 10);
  EXPECT_LT(finite, queries.size() * 9 / 10);
}

TEST(CloudDistance, TheShareWithinTheRadiusEqualsTheKdTreeSummary) {
  std::mt19937 rng(11);
  const auto cloud = randomPoints(rng, 5000, 0.2f);
  const auto queries = randomPoints(rng, 500, 0.24f);
  const KdTree3 tree(cloud);
  const CloudDistance exact =
      summariseNearestDistances(queries, tree.points(), tree.nearest(queries), 0.02);
  const CloudDistance fast = summariseDistances(distancesWithin(queries, cloud, 0.02), 0.02);
  EXPECT_EQ(fast.count, exact.count);
  EXPECT_EQ(fast.withinTolerance, exact.withinTolerance);
  // Over half are within the radius, so the median is one of the measured distances.
  ASSERT_GT(exact.withinTolerance, 0.5);
  EXPECT_EQ(fast.median, exact.median);
}

TEST(CloudDistance, NoQueriesOrNoCloudMeasureNothing) {
  EXPECT_TRUE(distancesWithin({}, {{0, 0, 0}}, 0.02).empty());
  const auto far = distancesWithin({{0, 0, 0}}, {}, 0.02);
  ASSERT_EQ(far.size(), 1u);
  EXPECT_TRUE(std::isinf(far[0]));
  EXPECT_EQ(summariseDistances({}, 0.02).count, 0u);
}

}  // namespace
}  // namespace graspscope
