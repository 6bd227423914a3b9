// graspscope: tests/engine/gsnet/seed_selection_test.cpp — graspable mask and pointnet2 FPS
// semantics.
#include "engine/gsnet/seed_selection.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "engine/core/error.h"

namespace graspscope::gsnet {
namespace {

using Pts = std::vector<Eigen::Vector3f>;

// A literal CPU model of pointnet2's furthest_point_sampling_kernel: `block` threads, thread t
// scanning k = t, t + block, …, then the shared-memory tree reduction.
std::vector<int> kernelModel(const Pts& p, int m) {
  const int n = static_cast<int>(p.size());
  const int pow2 = static_cast<int>(std::log(static_cast<double>(n)) / std::log(2.0));
  const int block = std::max(std::min(1 << pow2, 512), 1);
  std::vector<float> temp(p.size(), 1e10f), dists(static_cast<std::size_t>(block));
  std::vector<int> idx(static_cast<std::size_t>(m), 0), distsI(static_cast<std::size_t>(block));
  int old = 0;
  for (int j = 1; j < m; ++j) {
    const Eigen::Vector3f a = p[static_cast<std::size_t>(old)];
    for (int t = 0; t < block; ++t) {
      int besti = 0;
      float best = -1;
      for (int k = t; k < n; k += block) {
        const Eigen::Vector3f b = p[static_cast<std::size_t>(k)];
        const float mag = b.x() * b.x() + b.y() * b.y() + b.z() * b.z();
        if (mag <= 1e-3) continue;
        const float d = (b.x() - a.x()) * (b.x() - a.x()) + (b.y() - a.y()) * (b.y() - a.y()) +
                        (b.z() - a.z()) * (b.z() - a.z());
        const float d2 = std::min(d, temp[static_cast<std::size_t>(k)]);
        temp[static_cast<std::size_t>(k)] = d2;
        besti = d2 > best ? k : besti;
        best = d2 > best ? d2 : best;
      }
      dists[static_cast<std::size_t>(t)] = best;
      distsI[static_cast<std::size_t>(t)] = besti;
    }
    for (int s = block / 2; s >= 1; s /= 2)
      for (int t = 0; t < s; ++t) {
        const auto i1 = static_cast<std::size_t>(t), i2 = static_cast<std::size_t>(t + s);
        const float v1 = dists[i1], v2 = dists[i2];
        dists[i1] = std::max(v1, v2);
        distsI[i1] = v2 > v1 ? distsI[i2] : distsI[i1];
      }
    old = distsI[0];
    idx[static_cast<std::size_t>(j)] = old;
  }
  return idx;
}

TEST(GsnetGraspable, ArgmaxTiesAndThresholdInFloat) {
  const std::vector<float> bg = {0.0f, 1.0f, 2.0f, 0.0f, 0.0f, 0.0f};
  const std::vector<float> obj = {1.0f, 1.0f, 1.0f, 1.0f, 1.0f, 1.0f};
  const std::vector<float> g = {0.5f, 0.5f, 0.5f, 0.1f, 0.10000001f, 0.05f};
  const auto mask = graspableMask(bg, obj, g);
  // Tie → argmax 0 → background; exactly 0.1f is not > 0.1f.
  EXPECT_EQ(mask, (std::vector<std::uint8_t>{1, 0, 0, 0, 1, 0}));
  const std::vector<float> shortG = {0.5f};
  EXPECT_THROW(graspableMask(bg, obj, shortG), Error);
}

TEST(GsnetFps, KnownOrderOnALine) {
  // Index 4 lies within √1e−3 of the camera: never picked.
  const Pts p = {{1, 0, 0}, {2, 0, 0}, {5, 0, 0}, {3, 0, 0}, {0, 0, 0.01f}};
  // 0 first; 2 is furthest from it; then 3 (min dist 4); then 1; then every minimum is 0 and
  // the kernel's tie rule (block of 4 threads) picks index 0 again.
  EXPECT_EQ(furthestPointSample(p, 6), (std::vector<int>{0, 2, 3, 1, 0, 0}));
  EXPECT_EQ(furthestPointSample(p, 1), (std::vector<int>{0}));
  EXPECT_TRUE(furthestPointSample(p, 0).empty());
  EXPECT_TRUE(furthestPointSample(Pts{}, 5).empty());
}

TEST(GsnetFps, ExactTiesFollowTheBlockReduction) {
  // Points 1 and 2 are both at squared distance 1 from point 0. With a block of 4 threads the
  // reduction compares thread 0 with 1 last, so thread 2 (even) beats thread 1.
  const Pts p = {{0, 0, 1}, {1, 0, 1}, {-1, 0, 1}, {0, 0, 1.5f}};
  EXPECT_EQ(furthestPointSample(p, 2), (std::vector<int>{0, 2}));
}

TEST(GsnetFps, ExcludedFirstPointAndRepeatsWhenShort) {
  // Index 0 is at the origin: picked first regardless (the kernel writes idxs[0] = 0), then
  // never again. 3 reachable points for 6 picks: repeats follow the tie rule (k = 2 has the
  // best reduction rank among 1, 2, 3 in a block of 4).
  const Pts p = {{0, 0, 0}, {0, 0, 1}, {0, 0, 2}, {0, 0, 3}};
  EXPECT_EQ(furthestPointSample(p, 6), (std::vector<int>{0, 3, 2, 1, 2, 2}));
}

TEST(GsnetFps, MatchesTheKernelModelUnderHeavyTies) {
  // Integer-lattice points: many exactly equal distances, so the tie rule decides often;
  // n = 700 wraps the 512-thread block. m > n also covers the repeats.
  for (int n : {5, 37, 64, 300, 700}) {
    Pts p;
    for (int i = 0; i < n; ++i)
      p.emplace_back(static_cast<float>(i % 5), static_cast<float>((i / 5) % 4),
                     static_cast<float>(i / 20));
    p[static_cast<std::size_t>(n / 2)] = Eigen::Vector3f(0.01f, 0, 0);  // one excluded point
    EXPECT_EQ(furthestPointSample(p, n + 5), kernelModel(p, n + 5)) << "n = " << n;
  }
}

TEST(GsnetFps, NoReachablePointRepeatsZero) {
  const Pts p = {{0, 0, 0}, {0.01f, 0, 0}, {0, 0.02f, 0}};
  EXPECT_EQ(furthestPointSample(p, 4), (std::vector<int>(4, 0)));
}

TEST(GsnetFps, DistinctWhileCandidatesLast) {
  Pts p;
  for (int i = 0; i < 40; ++i)
    p.emplace_back(0.01f * static_cast<float>(i % 7), 0.013f * static_cast<float>(i / 7), 0.6f);
  const std::vector<int> s = furthestPointSample(p, 40);
  std::vector<int> sorted = s;
  std::sort(sorted.begin(), sorted.end());
  for (int i = 0; i < 40; ++i)
    EXPECT_EQ(sorted[static_cast<std::size_t>(i)], i);
}

TEST(GsnetSeeds, MapsCandidatesBackToCloud) {
  const Pts cloud = {{0, 0, 0.5f}, {0, 0, 0.6f}, {0, 0, 0.9f}, {0, 0, 0.7f}};
  const std::vector<float> bg = {0, 0, 0, 5};
  const std::vector<float> obj = {1, 1, 1, 1};
  const std::vector<float> g = {0.05f, 0.5f, 0.5f, 0.5f};
  // Candidates: cloud 1 and 2. FPS: candidate 0 (cloud 1), candidate 1 (cloud 2), then repeats.
  const SeedSelection s = selectSeeds(cloud, bg, obj, g, 4);
  EXPECT_EQ(s.graspable, (std::vector<int>{1, 2}));
  EXPECT_FALSE(s.noGraspable());
  EXPECT_TRUE(s.repeated);
  EXPECT_EQ(s.seeds, (std::vector<int>{1, 2, 1, 1}));
}

TEST(GsnetSeeds, NoGraspablePointIsFlaggedNotFatal) {
  const Pts cloud = {{0, 0, 0.5f}, {0, 0, 0.6f}};
  const std::vector<float> bg = {1, 1}, obj = {0, 0}, g = {0.9f, 0.9f};
  const SeedSelection s = selectSeeds(cloud, bg, obj, g);
  EXPECT_TRUE(s.noGraspable());
  EXPECT_TRUE(s.seeds.empty());
  EXPECT_TRUE(selectSeeds(Pts{}, {}, {}, {}).noGraspable());
}

}  // namespace
}  // namespace graspscope::gsnet
