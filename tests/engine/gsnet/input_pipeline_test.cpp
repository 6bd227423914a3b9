// graspscope: tests/engine/gsnet/input_pipeline_test.cpp — GSNet point sampling and voxelisation.
#include "engine/gsnet/input_pipeline.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "engine/core/error.h"

namespace graspscope::gsnet {
namespace {

TEST(GsnetSampling, WithoutReplacementWhenEnoughPoints) {
  const std::vector<int> idx = samplePointIndices(100, 30, 7);
  ASSERT_EQ(idx.size(), 30u);
  const std::set<int> unique(idx.begin(), idx.end());
  EXPECT_EQ(unique.size(), 30u);
  EXPECT_GE(*unique.begin(), 0);
  EXPECT_LT(*unique.rbegin(), 100);
  // Not simply the first 30 indices: the order is random like numpy.random.choice.
  EXPECT_FALSE(std::is_sorted(idx.begin(), idx.end()));
}

TEST(GsnetSampling, ExactlyEnoughIsAPermutation) {
  std::vector<int> idx = samplePointIndices(50, 50, 3);
  std::sort(idx.begin(), idx.end());
  for (int i = 0; i < 50; ++i)
    EXPECT_EQ(idx[static_cast<std::size_t>(i)], i);
}

TEST(GsnetSampling, ShortCloudKeepsAllThenDrawsWithReplacement) {
  const std::vector<int> idx = samplePointIndices(10, 25, 1);
  ASSERT_EQ(idx.size(), 25u);
  for (int i = 0; i < 10; ++i)
    EXPECT_EQ(idx[static_cast<std::size_t>(i)], i);
  for (std::size_t i = 10; i < idx.size(); ++i) {
    EXPECT_GE(idx[i], 0);
    EXPECT_LT(idx[i], 10);
  }
  // 15 draws from 10 values must repeat some.
  const std::set<int> extra(idx.begin() + 10, idx.end());
  EXPECT_LT(extra.size(), 15u);
}

TEST(GsnetSampling, DeterministicPerSeed) {
  EXPECT_EQ(samplePointIndices(20000, 15000, 42), samplePointIndices(20000, 15000, 42));
  EXPECT_NE(samplePointIndices(20000, 15000, 42), samplePointIndices(20000, 15000, 43));
  EXPECT_EQ(samplePointIndices(300, 15000, 5), samplePointIndices(300, 15000, 5));
  EXPECT_NE(samplePointIndices(300, 15000, 5), samplePointIndices(300, 15000, 6));
}

TEST(GsnetSampling, EdgeCases) {
  EXPECT_TRUE(samplePointIndices(10, 0, 1).empty());
  EXPECT_THROW(samplePointIndices(0, 5, 1), Error);
  const std::vector<int> one = samplePointIndices(1, 4, 9);
  EXPECT_EQ(one, std::vector<int>(4, 0));
}

TEST(GsnetSampling, GatherPoints) {
  const std::vector<Eigen::Vector3f> cloud = {{0, 0, 1}, {0, 1, 0}, {1, 0, 0}};
  const std::vector<int> idx = {2, 0, 2};
  const auto out = gatherPoints(cloud, idx);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0], cloud[2]);
  EXPECT_EQ(out[1], cloud[0]);
  const std::vector<int> bad = {3};
  EXPECT_THROW(gatherPoints(cloud, bad), Error);
}

TEST(GsnetVoxels, FloorNotTruncation) {
  EXPECT_EQ(voxelCoordinate({-0.001f, 0.0049f, 0.005f}), Eigen::Vector3i(-1, 0, 1));
  EXPECT_EQ(voxelCoordinate({-0.005f, -0.0051f, -0.0149f}), Eigen::Vector3i(-1, -2, -3));
  EXPECT_EQ(voxelCoordinate({0.0f, -0.0f, 1.0f}), Eigen::Vector3i(0, 0, 200));
  EXPECT_EQ(voxelCoordinate({0.012f, 0.0f, 0.0f}, 0.01f), Eigen::Vector3i(1, 0, 0));
  EXPECT_THROW(voxelCoordinate({std::nanf(""), 0.0f, 0.0f}), Error);
}

TEST(GsnetVoxels, UniqueVoxelsInFirstOccurrenceOrder) {
  const std::vector<Eigen::Vector3f> pts = {
      {-0.001f, 0.001f, 0.5f},    // voxel (−1, 0, 100)
      {-0.004f, 0.004f, 0.502f},  // same voxel
      {0.001f, 0.001f, 0.5f},     // (0, 0, 100): the sign matters
      {-0.0001f, 0.0f, 0.5049f},  // back to the first voxel
      {0.3f, -0.2f, 0.9f}};
  const SparseVoxels v = voxelize(pts);
  ASSERT_EQ(v.coords.size(), 3u);
  EXPECT_EQ(v.coords[0], (std::array<std::int32_t, 4>{0, -1, 0, 100}));
  EXPECT_EQ(v.coords[1], (std::array<std::int32_t, 4>{0, 0, 0, 100}));
  EXPECT_EQ(v.quantize2original, (std::vector<int>{0, 0, 1, 0, 2}));
  EXPECT_EQ(v.representative, (std::vector<int>{0, 2, 4}));
  // Every point's voxel row holds that point's coordinate.
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const auto& c = v.coords[static_cast<std::size_t>(v.quantize2original[i])];
    EXPECT_EQ(Eigen::Vector3i(c[1], c[2], c[3]), voxelCoordinate(pts[i]));
  }
}

TEST(GsnetVoxels, BatchIndexSeparatesClouds) {
  const std::vector<Eigen::Vector3f> a = {{0.01f, 0.01f, 0.5f}, {0.011f, 0.011f, 0.501f}};
  const std::vector<Eigen::Vector3f> b = {{0.01f, 0.01f, 0.5f}};
  const SparseVoxels v = voxelizeBatch({a, b});
  ASSERT_EQ(v.coords.size(), 2u);
  EXPECT_EQ(v.coords[0][0], 0);
  EXPECT_EQ(v.coords[1][0], 1);
  EXPECT_EQ(v.quantize2original, (std::vector<int>{0, 0, 1}));
  EXPECT_EQ(v.representative, (std::vector<int>{0, 2}));
  EXPECT_TRUE(voxelize({}).coords.empty());
}

}  // namespace
}  // namespace graspscope::gsnet
