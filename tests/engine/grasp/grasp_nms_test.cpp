// graspscope: tests/engine/grasp/grasp_nms_test.cpp
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "engine/core/random.h"
#include "engine/grasp/grasp_nms.h"
#include "io/formats/grasp_files.h"
#include "tests/support/test_paths.h"

namespace graspscope {
namespace {

Grasp at(double score, Eigen::Vector3d t, double yawDeg = 0) {
  Grasp g;
  g.score = score;
  g.translation = t;
  g.rotation = Eigen::AngleAxisd(yawDeg * M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return g;
}

GraspGroup randomGrasps(std::size_t n, std::uint64_t seed, double spread) {
  SplitMix64 rng(seed);
  GraspGroup out;
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::Quaterniond q(rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5,
                         rng.uniform() - 0.5);
    Grasp g;
    g.score = rng.uniform();
    g.rotation = q.normalized().toRotationMatrix();
    g.translation =
        Eigen::Vector3d(rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5) * spread +
        Eigen::Vector3d(0, 0, 0.5);
    out.push_back(g);
  }
  return out;
}

TEST(GraspNms, ReproducesTheReferenceFixtureExactly) {
  GRASPSCOPE_REQUIRE_FIXTURES();
  const GraspGroup in = io::readGraspGroup((test::fixturesDir() / "nms_input_2000.npy").string());
  const GraspGroup want =
      io::readGraspGroup((test::fixturesDir() / "nms_output_2000.npy").string());
  for (auto* nms : {&graspNmsReference, &graspNms}) {
    const auto kept = (*nms)(in, {});
    ASSERT_EQ(kept.size(), want.size());
    for (std::size_t i = 0; i < kept.size(); ++i) {
      EXPECT_EQ(in[kept[i]].toRow(), want[i].toRow()) << "row " << i;
    }
  }
}

TEST(GraspNms, ThresholdsAreStrict) {
  const double t = 0.03;
  // just under the translation threshold and the same rotation: suppressed
  EXPECT_EQ(graspNmsReference({at(0.9, {0, 0, 0}), at(0.8, {t - 1e-9, 0, 0})}).size(), 1u);
  // exactly at or just over it: kept
  EXPECT_EQ(graspNmsReference({at(0.9, {0, 0, 0}), at(0.8, {t + 1e-9, 0, 0})}).size(), 2u);
  // close in space, rotation just under / over 30°
  EXPECT_EQ(graspNmsReference({at(0.9, {0, 0, 0}), at(0.8, {0.001, 0, 0}, 29.99)}).size(), 1u);
  EXPECT_EQ(graspNmsReference({at(0.9, {0, 0, 0}), at(0.8, {0.001, 0, 0}, 30.01)}).size(), 2u);
}

TEST(GraspNms, FlippedTwinIsKeptAndOrderIsByScore) {
  Grasp a = at(0.5, {0, 0, 0});
  Grasp twin = a;  // rotated 180° about the approach axis: the same physical grasp
  twin.score = 0.9;
  twin.rotation = a.rotation * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const auto kept = graspNmsReference({a, twin});
  EXPECT_EQ(kept, (std::vector<std::size_t>{1, 0}));
}

TEST(GraspNms, TiesKeepInputOrderAndEdgeSizesWork) {
  EXPECT_TRUE(graspNmsReference({}).empty());
  EXPECT_TRUE(graspNms({}).empty());
  EXPECT_EQ(graspNms({at(0.1, {1, 2, 3})}), (std::vector<std::size_t>{0}));
  // Equal scores: the earlier grasp wins and suppresses the later one.
  EXPECT_EQ(graspNmsReference({at(0.5, {0, 0, 0}), at(0.5, {0.01, 0, 0})}),
            (std::vector<std::size_t>{0}));
  EXPECT_EQ(graspNms({at(0.5, {0, 0, 0}), at(0.5, {0.01, 0, 0})}), (std::vector<std::size_t>{0}));
}

TEST(GraspNms, SuppressedGraspsDoNotSuppressOthers) {
  // b is suppressed by a; c is near b but far from a, so c survives.
  const GraspGroup g = {at(0.9, {0, 0, 0}), at(0.8, {0.025, 0, 0}), at(0.7, {0.05, 0, 0})};
  EXPECT_EQ(graspNmsReference(g), (std::vector<std::size_t>{0, 2}));
  EXPECT_EQ(graspNms(g), (std::vector<std::size_t>{0, 2}));
}

TEST(GraspNms, FastPathEqualsTheDefinitionOnRandomSets) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    for (double spread : {0.1, 0.5}) {
      const GraspGroup g = randomGrasps(10000, seed, spread);
      EXPECT_EQ(graspNms(g), graspNmsReference(g)) << "seed " << seed << " spread " << spread;
    }
  }
  // Other thresholds, including a rotation threshold of half a turn and tiny ones.
  const GraspGroup small = randomGrasps(3000, 5, 0.2);
  for (NmsThresholds t :
       {NmsThresholds{0.1, M_PI}, NmsThresholds{0.01, 0.01}, NmsThresholds{0.05, 1.0}})
    EXPECT_EQ(graspNms(small, t), graspNmsReference(small, t))
        << t.translation << " " << t.rotation;
  // Negative coordinates and cells straddling zero.

  GraspGroup g = randomGrasps(3000, 9, 0.2);
  for (auto& x : g)
    x.translation -= Eigen::Vector3d(0.1, 0.1, 0.6);
  EXPECT_EQ(graspNms(g), graspNmsReference(g));
}

}  // namespace
}  // namespace graspscope
