// graspscope: tests/engine/gsnet/gsnet_full_size_test.cpp — FPS and cylinder grouping at GSNet's
// sizes (15,000 candidates → 1024 seeds; 1024 cylinders): the results are checked, the timings
// printed.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <random>
#include <set>

#include "engine/gsnet/approach_views.h"
#include "engine/gsnet/cylinder_query.h"
#include "engine/gsnet/seed_selection.h"

namespace graspscope::gsnet {
namespace {

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// A cloud like a tabletop frame: a 0.6 m × 0.6 m patch 0.4–0.9 m from the camera.
std::vector<Eigen::Vector3f> tabletop(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> xy(-0.3f, 0.3f), z(0.4f, 0.9f);
  std::vector<Eigen::Vector3f> pts(n);
  for (auto& p : pts)
    p = Eigen::Vector3f(xy(rng), xy(rng), z(rng));
  return pts;
}

TEST(GsnetTiming, FpsAndCylinderGroupingAtGsnetSizes) {
  const auto cloud = tabletop(15000, 2);
  auto t0 = std::chrono::steady_clock::now();
  const std::vector<int> fps = furthestPointSample(cloud, kNumSeeds);
  const double fpsMs = msSince(t0);
  ASSERT_EQ(fps.size(), 1024u);
  EXPECT_EQ(std::set<int>(fps.begin(), fps.end()).size(), 1024u);
  EXPECT_EQ(fps[0], 0);

  std::vector<Eigen::Vector3f> seeds;
  std::vector<int> views;
  for (std::size_t i = 0; i < fps.size(); ++i) {
    seeds.push_back(cloud[static_cast<std::size_t>(fps[i])]);
    views.push_back(static_cast<int>((i * 131) % 300));
  }
  const auto rots = topViewRotations(views);
  t0 = std::chrono::steady_clock::now();
  const std::vector<int> idx = cylinderQuery(seeds, seeds, rots);
  const double queryMs = msSince(t0);
  t0 = std::chrono::steady_clock::now();
  const auto grouped = groupedLocalXyz(seeds, seeds, rots, idx);
  const double groupMs = msSince(t0);
  const double cylMs = queryMs + groupMs;
  ASSERT_EQ(idx.size(), 1024u * 16u);
  ASSERT_EQ(grouped.size(), idx.size());
  // Each seed lies in its own cylinder (q = 0), so nobody falls back to index 0 unless it is 0.
  for (std::size_t j = 0; j < seeds.size(); ++j) {
    bool self = false;
    for (int s = 0; s < 16; ++s)
      self = self || idx[j * 16 + static_cast<std::size_t>(s)] == static_cast<int>(j);
    const bool full = idx[j * 16 + 15] != idx[j * 16];
    EXPECT_TRUE(self || full) << j;
  }
  std::printf(
      "[ timing ] FPS 15000 → 1024: %.1f ms; 1024 seeds: cylinder query %.2f ms, "
      "grouping %.2f ms\n",
      fpsMs, queryMs, groupMs);
  // Speed is the benchmark's business (bench/, docs/benchmarks.md), not a test's: the
  // timings are only printed.
  (void)cylMs;
}

}  // namespace
}  // namespace graspscope::gsnet
