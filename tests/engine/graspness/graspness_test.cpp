// graspscope: tests/engine/graspness/graspness_test.cpp — graspness from labels, by hand and on a
// generated scene.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "engine/geometry/mesh_sampling.h"
#include "engine/geometry/sdf_builder.h"
#include "engine/grasp/grasp_grid.h"
#include "engine/graspness/graspness.h"
#include "engine/synth/grasp_labeler.h"
#include "engine/synth/shapes.h"
#include "io/formats/grasp_files.h"

namespace graspscope {
namespace {

constexpr int kPerPoint = 300 * 48;

TEST(PointGraspness, CountsFeasibleGraspsOverAllFourteenThousand) {
  // Point 0: 1440 grasps at μ = 0.5, 50 at exactly μ = 0.8 (counted: ≤ 0.8), 100 at 0.9 (too
  // slippery), 30 feasible but colliding, the rest −1. Point 1: nothing feasible.
  std::vector<float> scores(2 * kPerPoint, -1.f);
  std::vector<std::uint8_t> collision(2 * kPerPoint, 0);
  int k = 0;
  for (int i = 0; i < 1440; ++i)
    scores[k++] = 0.5f;
  for (int i = 0; i < 50; ++i)
    scores[k++] = 0.8f;
  for (int i = 0; i < 100; ++i)
    scores[k++] = 0.9f;
  for (int i = 0; i < 30; ++i) {
    scores[k] = 0.3f;
    collision[k++] = 1;
  }
  double g[2];
  labelPointGraspness(scores.data(), collision.data(), 2, 0.8, GraspnessMeasure::FeasibleRatio, g);
  EXPECT_DOUBLE_EQ(g[0], 1490.0 / 14400.0);
  EXPECT_DOUBLE_EQ(g[1], 0.0);
  // Object-level: collisions ignored.
  labelPointGraspness(scores.data(), nullptr, 2, 0.8, GraspnessMeasure::FeasibleRatio, g);
  EXPECT_DOUBLE_EQ(g[0], 1520.0 / 14400.0);
  // Mean and max of 1.1 − μ over the feasible grasps.
  labelPointGraspness(scores.data(), collision.data(), 1, 0.8, GraspnessMeasure::MaxScore, g);
  EXPECT_NEAR(g[0], 0.6, 1e-6);
  labelPointGraspness(scores.data(), collision.data(), 1, 0.8, GraspnessMeasure::MeanScore, g);
  EXPECT_NEAR(g[0], (1440 * 0.6 + 50 * (1.1 - 0.8f)) / 14400.0, 1e-6);
}

TEST(PointGraspness, MinMaxNormalisationAndTheConstantFrame) {
  std::vector<double> v = {0.1, 0.3, 0.2};
  EXPECT_TRUE(normalizeMinMax(v));
  EXPECT_DOUBLE_EQ(v[0], 0.0);
  EXPECT_DOUBLE_EQ(v[1], 1.0);
  EXPECT_NEAR(v[2], 0.5, 1e-15);

  std::vector<double> flat = {0.25, 0.25};
  EXPECT_FALSE(normalizeMinMax(flat));
  EXPECT_EQ(flat, (std::vector<double>{0.0, 0.0}));  // zeros, not NaN
}

TEST(ViewGraspness, CountsFortyEightGraspsPerViewAndNormalisesPerPoint) {
  std::vector<float> scores(kPerPoint, -1.f);
  // View 7: all 48 feasible at μ ≤ 0.6; view 8: 12 of them; view 9: μ = 0.7 (not counted).
  for (int i = 0; i < 48; ++i)
    scores[7 * 48 + i] = 0.4f;
  for (int i = 0; i < 12; ++i)
    scores[8 * 48 + i] = 0.6f;
  for (int i = 0; i < 48; ++i)
    scores[9 * 48 + i] = 0.7f;
  std::vector<int> identity(300);
  for (int j = 0; j < 300; ++j)
    identity[j] = j;
  const std::vector<float> g =
      viewGraspness(scores.data(), nullptr, identity, 0.6, GraspnessMeasure::FeasibleRatio);
  EXPECT_FLOAT_EQ(g[7], 1.f / (1.f + 1e-5f));
  EXPECT_FLOAT_EQ(g[8], 0.25f / (1.f + 1e-5f));
  EXPECT_FLOAT_EQ(g[9], 0.f);
  EXPECT_FLOAT_EQ(g[0], 0.f);
  // Re-indexing: the template view j reads label view viewIndex[j].
  std::vector<int> shifted(300, 0);
  shifted[3] = 7;
  EXPECT_FLOAT_EQ(
      viewGraspness(scores.data(), nullptr, shifted, 0.6, GraspnessMeasure::FeasibleRatio)[3],
      1.f / (1.f + 1e-5f));
}

TEST(ViewGraspness, ReindexingFollowsTheObjectRotation) {
  const auto views = generateViews(300, ViewPrecision::Float64);
  const auto same = reindexViews(Eigen::Matrix3d::Identity(), views);
  for (int j = 0; j < 300; ++j)
    EXPECT_EQ(same[j], j);
  // Rotated by R, label view k lands at R·v_k: template view j reads the k with R·v_k ≈ v_j.
  const Eigen::Matrix3d r =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const auto idx = reindexViews(r, views);
  for (int j = 0; j < 300; ++j) {
    const Eigen::Vector3f landed = r.cast<float>() * views[idx[j]];
    EXPECT_LT((landed - views[j]).norm(), 0.2f)
        << j;  // neighbours on a 300-view lattice are ~0.2 apart
    for (int k = 0; k < 300; k += 37)
      EXPECT_LE((landed - views[j]).norm(), (r.cast<float>() * views[k] - views[j]).norm() + 1e-6f);
  }
}

TEST(ViewGraspness, ABoxFacePeaksNearItsNormal) {
  const Mesh box = makeBox({0.06f, 0.05f, 0.04f});
  std::vector<Eigen::Vector3f> pts;
  for (const auto& s : sampleSurfaceEven(box, 0.003f, 2))
    pts.push_back(s.point);
  GraspLabelOptions o;
  o.gripper = io::defaultGripperSpec().evaluation;
  const GraspLabeler labeler(box, std::make_shared<const SdfGrid>(buildSdf(box)), pts, o);
  std::vector<float> scores(kPerPoint), offsets(3 * kPerPoint);
  std::vector<std::uint8_t> collision(kPerPoint);
  labeler.label({0.f, 0.f, 0.02f},
                {scores.data(), offsets.data(), collision.data()});  // top face centre
  for (std::size_t i = 0; i < scores.size(); ++i)
    if (collision[i]) scores[i] = 0.f;
  const auto views = generateViews(300, ViewPrecision::GraspNetApiFloat32);
  const std::vector<float> g =
      viewGraspness(scores.data(), nullptr, reindexViews(Eigen::Matrix3d::Identity(), views), 0.6,
                    GraspnessMeasure::FeasibleRatio);
  const int best = static_cast<int>(std::max_element(g.begin(), g.end()) - g.begin());
  const double angle = std::acos(std::clamp<double>(views[best].z(), -1, 1)) * 180 / M_PI;
  EXPECT_LT(angle, 20.0) << "best view " << best;
  // Views from below the face see nothing.
  for (int v = 0; v < 300; ++v)
    if (views[v].z() < -0.2f) EXPECT_FLOAT_EQ(g[v], 0.f) << v;
}

}  // namespace
}  // namespace graspscope
