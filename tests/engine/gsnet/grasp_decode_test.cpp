// graspscope: tests/engine/gsnet/grasp_decode_test.cpp — top views and pred_decode.
#include "engine/gsnet/grasp_decode.h"

#include <gtest/gtest.h>

#include "engine/core/error.h"
#include "engine/gsnet/approach_views.h"

namespace graspscope::gsnet {
namespace {

void expectMatrixNear(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b, double tol) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(a(r, c), b(r, c), tol) << "(" << r << ", " << c << ")";
}

TEST(GsnetViews, TopViewArgmaxXyzAndRotation) {
  std::vector<float> scores(2 * 300, 0.0f);
  scores[17] = 2.0f;
  scores[300 + 299] = 1.0f;
  scores[300 + 5] = 1.0f;  // tie with 299: the first maximum wins
  const std::vector<int> top = topViewIndices(scores);
  EXPECT_EQ(top, (std::vector<int>{17, 5}));
  EXPECT_THROW(topViewIndices(std::vector<float>(301)), Error);

  const std::vector<int> inds = {0, 299};
  const auto xyz = topViewXyz(inds);
  EXPECT_NEAR(xyz[0].x(), 0.081582f, 1e-6f);
  EXPECT_NEAR(xyz[0].z(), -0.996667f, 1e-6f);
  EXPECT_NEAR(xyz[1].y(), -0.078736f, 1e-6f);
  const auto rot = topViewRotations(inds);
  Eigen::Matrix3d want;
  want << -0.081582, 0, 0.996667, 0, -1, 0, 0.996667, 0, 0.081582;
  expectMatrixNear(rot[0].cast<double>(), want, 2e-6);
  EXPECT_THROW(topViewXyz(std::vector<int>{300}), Error);
  EXPECT_THROW(topViewRotations(std::vector<int>{-1}), Error);
}

TEST(GsnetDecode, ArgmaxAngleDepthWidthRotation) {
  const std::vector<Eigen::Vector3f> seeds = {{0.1f, -0.05f, 0.6f}, {0, 0, 0.7f}, {0, 0.1f, 0.5f}};
  const std::vector<int> views = {299, 0, 42};
  const auto xyz = topViewXyz(views);
  std::vector<float> scores(3 * 48, -0.5f), widths(3 * 48, 0.3f);
  // Seed 0: cell 3·4 + 2 (angle bin 3, depth bin 2), width pred 0.5 → 0.06 m.
  scores[14] = 1.25f;
  widths[14] = 0.5f;
  // Seed 1: two equal maxima at cells 9 and 40 → the first (angle 2, depth 1); width clamps to
  // 0.1.
  scores[48 + 9] = 0.7f;
  scores[48 + 40] = 0.7f;
  widths[48 + 9] = 1.0f;
  // Seed 2: every score negative, max at cell 47 (angle 11, depth 3); negative width → 0.
  scores[96 + 47] = -0.1f;
  widths[96 + 47] = -0.2f;

  const GraspGroup g = decodeGrasps(seeds, xyz, scores, widths);
  ASSERT_EQ(g.size(), 3u);
  EXPECT_EQ(g[0].score, 1.25);
  EXPECT_EQ(g[0].width, static_cast<double>(1.2f * 0.5f / 10.0f));
  EXPECT_NEAR(g[0].width, 0.06, 1e-8);
  EXPECT_EQ(g[0].depth, static_cast<double>(0.03f));
  EXPECT_EQ(g[0].height, static_cast<double>(0.02f));
  EXPECT_EQ(g[0].objectId, -1.0);
  EXPECT_EQ(g[0].translation, seeds[0].cast<double>());
  // Reference §2.4 test vector R(−v299, 3π/12).
  Eigen::Matrix3d want;
  want << -0.021360, -0.866962, 0.497916, 0.078736, 0.495024, 0.865305, -0.996667, 0.057687,
      0.057687;
  expectMatrixNear(g[0].rotation, want, 2e-6);
  EXPECT_EQ(g[0].rotation, viewpointToMatrix(-xyz[0].cast<double>(), 3 * M_PI / 12).cast<double>());

  EXPECT_EQ(g[1].score, static_cast<double>(0.7f));
  EXPECT_EQ(g[1].depth, static_cast<double>(0.02f));
  EXPECT_EQ(g[1].width, static_cast<double>(0.1f));
  EXPECT_EQ(g[1].rotation, viewpointToMatrix(-xyz[1].cast<double>(), 2 * M_PI / 12).cast<double>());

  EXPECT_EQ(g[2].score, static_cast<double>(-0.1f));
  EXPECT_EQ(g[2].depth, static_cast<double>(0.04f));
  EXPECT_EQ(g[2].width, 0.0);
  EXPECT_EQ(g[2].rotation,
            viewpointToMatrix(-xyz[2].cast<double>(), 11 * M_PI / 12).cast<double>());

  // The row layout is graspnetAPI's: score, width, height, depth, R row-major, t, id.
  const auto r = g[0].toRow();
  EXPECT_EQ(r[5], g[0].rotation(0, 1));
  EXPECT_EQ(r[13], g[0].translation.x());
  EXPECT_EQ(r[16], -1.0);
}

TEST(GsnetDecode, SizeMismatchThrows) {
  const std::vector<Eigen::Vector3f> seeds(2, Eigen::Vector3f::Zero());
  const auto xyz = topViewXyz(std::vector<int>{0, 1});
  EXPECT_THROW(decodeGrasps(seeds, xyz, std::vector<float>(95), std::vector<float>(96)), Error);
  EXPECT_TRUE(decodeGrasps({}, {}, {}, {}).empty());
}

}  // namespace
}  // namespace graspscope::gsnet
