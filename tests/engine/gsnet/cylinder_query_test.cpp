// graspscope: tests/engine/gsnet/cylinder_query_test.cpp — CloudCrop's cylinder query and grouping.
#include "engine/gsnet/cylinder_query.h"

#include <gtest/gtest.h>

#include <random>

#include "engine/core/error.h"
#include "engine/grasp/grasp_grid.h"

namespace graspscope::gsnet {
namespace {

using Pts = std::vector<Eigen::Vector3f>;
using Rots = std::vector<Eigen::Matrix3f>;

std::vector<int> row(const std::vector<int>& idx, std::size_t centre, int k = 16) {
  return {idx.begin() + static_cast<long>(centre) * k,
          idx.begin() + static_cast<long>(centre + 1) * k};
}

TEST(GsnetCylinder, StrictBoundaries) {
  const Eigen::Vector3f c(0.1f, -0.2f, 0.6f);
  const Eigen::Matrix3f id = Eigen::Matrix3f::Identity();
  const auto at = [&](float x, float y, float z) {
    return Eigen::Vector3f(c.x() + x, c.y() + y, c.z() + z);
  };
  const CylinderParams p;
  // Along the gripper x axis: −0.02 < q_x < 0.04, both ends open.
  EXPECT_TRUE(insideCylinder(c, c, id, p));
  EXPECT_TRUE(insideCylinder(Eigen::Vector3f(0.0399f, 0, 0), Eigen::Vector3f::Zero(), id, p));
  EXPECT_FALSE(insideCylinder(Eigen::Vector3f(0.04f, 0, 0), Eigen::Vector3f::Zero(), id, p));
  EXPECT_TRUE(insideCylinder(Eigen::Vector3f(-0.0199f, 0, 0), Eigen::Vector3f::Zero(), id, p));
  EXPECT_FALSE(insideCylinder(Eigen::Vector3f(-0.02f, 0, 0), Eigen::Vector3f::Zero(), id, p));
  // Radially: q_y² + q_z² < 0.05² (0.05 itself is out).
  EXPECT_FALSE(insideCylinder(Eigen::Vector3f(0, 0.05f, 0), Eigen::Vector3f::Zero(), id, p));
  EXPECT_TRUE(insideCylinder(Eigen::Vector3f(0, 0.0499f, 0), Eigen::Vector3f::Zero(), id, p));
  EXPECT_FALSE(insideCylinder(Eigen::Vector3f(0, 0.036f, 0.036f), Eigen::Vector3f::Zero(), id, p));
  EXPECT_TRUE(insideCylinder(at(0.01f, 0.035f, -0.035f), c, id, p));
  // The frame matters: towards +z makes the camera z the gripper x.
  const Eigen::Matrix3f r = viewpointToMatrix(Eigen::Vector3d(0, 0, 1), 0.0);
  EXPECT_TRUE(insideCylinder(at(0, 0, 0.03f), c, r, p));
  EXPECT_FALSE(insideCylinder(at(0, 0, -0.03f), c, r, p));
  EXPECT_TRUE(insideCylinder(at(0.045f, 0, 0), c, r, p));    // radial 0.045 in this frame
  EXPECT_FALSE(insideCylinder(at(0.045f, 0, 0), c, id, p));  // q_x = 0.045 in the other
}

TEST(GsnetCylinder, FirstHitsInIndexOrderNotNearest) {
  // 20 inside points, the nearest ones last, with outside points interleaved.
  Pts pts;
  std::vector<int> inside;
  for (int i = 0; i < 30; ++i) {
    if (i % 3 == 2) {
      pts.emplace_back(0.5f, 0.0f, 0.0f);  // outside
    } else {
      pts.emplace_back(0.035f - 0.0015f * static_cast<float>(i), 0.0f, 0.0f);
      inside.push_back(i);
    }
  }
  const Pts centre = {Eigen::Vector3f::Zero()};
  const Rots rot = {Eigen::Matrix3f::Identity()};
  const std::vector<int> idx = cylinderQuery(pts, centre, rot);
  ASSERT_EQ(idx.size(), 16u);
  EXPECT_EQ(idx, std::vector<int>(inside.begin(), inside.begin() + 16));
}

TEST(GsnetCylinder, PadsWithFirstHitAndEmptyGivesZeros) {
  const Pts pts = {{1, 1, 1}, {0.01f, 0, 0}, {2, 2, 2}, {0, 0.01f, 0}, {0, 0, 0.01f}};
  const Pts centres = {Eigen::Vector3f::Zero(), Eigen::Vector3f(5, 5, 5)};
  const Rots rots(2, Eigen::Matrix3f::Identity());
  const std::vector<int> idx = cylinderQuery(pts, centres, rots);
  ASSERT_EQ(idx.size(), 32u);
  std::vector<int> want(16, 1);
  want[1] = 3;
  want[2] = 4;
  EXPECT_EQ(row(idx, 0), want);
  EXPECT_EQ(row(idx, 1), std::vector<int>(16, 0));
  CylinderParams small;
  small.nsample = 2;
  EXPECT_EQ(cylinderQuery(pts, centres, rots, small), (std::vector<int>{1, 3, 0, 0}));
  small.nsample = 0;
  EXPECT_THROW(cylinderQuery(pts, centres, rots, small), Error);
  EXPECT_THROW(cylinderQuery(pts, centres, Rots{}), Error);
}

TEST(GsnetCylinder, GridMatchesBruteForce) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> u(-0.15f, 0.15f);
  Pts pts(1500);
  for (auto& p : pts)
    p = Eigen::Vector3f(u(rng), u(rng), 0.6f + u(rng));
  Pts centres(pts.begin(), pts.begin() + 300);
  Rots rots;
  const auto& views = generateViews(300, ViewPrecision::Float64);
  for (std::size_t i = 0; i < centres.size(); ++i)
    rots.push_back(viewpointToMatrix(-views[(i * 37) % 300].cast<double>(), 0.0));
  const std::vector<int> idx = cylinderQuery(pts, centres, rots);
  int padded = 0;
  for (std::size_t j = 0; j < centres.size(); ++j) {
    std::vector<int> want(16, 0);
    int cnt = 0;
    for (std::size_t k = 0; k < pts.size() && cnt < 16; ++k) {
      if (!insideCylinder(pts[k], centres[j], rots[j])) continue;
      if (cnt == 0) std::fill(want.begin(), want.end(), static_cast<int>(k));
      want[static_cast<std::size_t>(cnt++)] = static_cast<int>(k);
    }
    padded += cnt < 16;
    ASSERT_EQ(row(idx, j), want) << "centre " << j;
  }
  EXPECT_GT(padded, 0);  // both full and padded cylinders were exercised
  EXPECT_LT(padded, 300);
}

TEST(GsnetGrouping, NormalisedRotatedXyz) {
  const Pts pts = {{0.11f, 0.22f, 0.63f}, {0.1f, 0.2f, 0.6f}};
  const Pts centres = {{0.1f, 0.2f, 0.6f}};
  // towards +z: R = [[0,0,−1],[0,1,0],[1,0,0]] (reference §2.4).
  const Rots rots = {viewpointToMatrix(Eigen::Vector3d(0, 0, 1), 0.0)};
  std::vector<int> idx(16, 1);
  idx[0] = 0;
  const auto g = groupedLocalXyz(pts, centres, rots, idx);
  ASSERT_EQ(g.size(), 16u);
  // (p − c)/0.05 = (0.2, 0.4, 0.6); as a row times R: (0.6, 0.4, −0.2).
  EXPECT_NEAR(g[0].x(), 0.6f, 1e-5f);
  EXPECT_NEAR(g[0].y(), 0.4f, 1e-5f);
  EXPECT_NEAR(g[0].z(), -0.2f, 1e-5f);
  EXPECT_EQ(g[1], Eigen::Vector3f::Zero());
  idx[3] = 7;
  EXPECT_THROW(groupedLocalXyz(pts, centres, rots, idx), Error);
  EXPECT_THROW(groupedLocalXyz(pts, centres, rots, std::vector<int>(3, 0)), Error);
}

}  // namespace
}  // namespace graspscope::gsnet
