// graspscope: tests/engine/gsnet/training_labels_test.cpp — view re-indexing, seed labels, matching
// and score targets.
#include "engine/gsnet/training_labels.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numeric>

#include "engine/core/error.h"

namespace graspscope::gsnet {
namespace {

// One object's label arrays, all grasps μ = −1 and width 0.05 unless set.
struct LabelArrays {
  std::vector<Eigen::Vector3f> points;
  std::vector<float> scores, widths;
  explicit LabelArrays(std::vector<Eigen::Vector3f> p)
      : points(std::move(p)),
        scores(points.size() * kGraspsPerPoint, -1.0f),
        widths(points.size() * kGraspsPerPoint, 0.05f) {}
  float& mu(int point, int view, int cell) {
    return scores[(static_cast<std::size_t>(point) * kNumViews + view) * kGraspsPerView + cell];
  }
  float& width(int point, int view, int cell) {
    return widths[(static_cast<std::size_t>(point) * kNumViews + view) * kGraspsPerView + cell];
  }
  ObjectGraspLabels view(const Eigen::Matrix<float, 3, 4>& pose) const {
    return {pose, points, scores, widths};
  }
};

Eigen::Matrix<float, 3, 4> poseOf(const Eigen::Matrix3f& r, const Eigen::Vector3f& t) {
  Eigen::Matrix<float, 3, 4> p;
  p << r, t;
  return p;
}

// The rotation that carries template view j onto template view k.
Eigen::Matrix3f carry(int j, int k) {
  const auto& v = templateViews();
  return Eigen::Quaternionf::FromTwoVectors(v[static_cast<std::size_t>(j)],
                                            v[static_cast<std::size_t>(k)])
      .toRotationMatrix();
}

TEST(GsnetLabels, IdentityPoseKeepsViewIndices) {
  std::vector<int> want(300);
  std::iota(want.begin(), want.end(), 0);
  EXPECT_EQ(reindexLabelViews(Eigen::Matrix3f::Identity()), want);
}

TEST(GsnetLabels, RotatedPoseMapsTheCarriedView) {
  for (const auto& [j, k] : {std::pair{10, 150}, std::pair{0, 299}, std::pair{77, 3}}) {
    const std::vector<int> idx = reindexLabelViews(carry(j, k));
    EXPECT_EQ(idx[static_cast<std::size_t>(k)], j) << j << " → " << k;
  }
}

TEST(GsnetLabels, SeedsTakeNearestLabelPointAndViewGraspness) {
  LabelArrays a({{0, 0, 0}, {0.05f, 0, 0}});
  LabelArrays b({{0, 0, 0}});
  // Object a, point 1, label view 5: 24 valid grasps (μ in (0, 0.6]) among invalid ones.
  for (int c = 0; c < 24; ++c)
    a.mu(1, 5, c) = c == 0 ? 0.6f : 0.3f;
  a.mu(1, 5, 30) = 0.7f;  // above 0.6: not counted
  a.mu(1, 5, 31) = 0.0f;  // collision: not counted
  for (int c = 0; c < 48; ++c)
    a.mu(1, 7, c) = 0.2f;  // a full view
  const Eigen::Vector3f ta(0, 0, 0.5f), tb(0.3f, 0, 0.5f);
  const std::vector<ObjectGraspLabels> objects = {a.view(poseOf(Eigen::Matrix3f::Identity(), ta)),
                                                  b.view(poseOf(Eigen::Matrix3f::Identity(), tb))};
  const std::vector<Eigen::Vector3f> seeds = {{0.049f, 0, 0.5f}, {0.29f, 0.01f, 0.5f}};
  const SeedGraspLabels l = assignSeedLabels(objects, seeds);
  EXPECT_EQ(l.object, (std::vector<int>{0, 1}));
  EXPECT_EQ(l.labelPoint, (std::vector<int>{1, 0}));
  EXPECT_EQ(l.points[0], Eigen::Vector3f(0.05f, 0, 0.5f));
  EXPECT_EQ(l.points[1], tb);
  ASSERT_EQ(l.viewGraspness.size(), 600u);
  const float span = 1.0f + 1e-5f;
  EXPECT_FLOAT_EQ(l.viewGraspness[5], 0.5f / span);
  EXPECT_FLOAT_EQ(l.viewGraspness[7], 1.0f / span);
  EXPECT_EQ(l.viewGraspness[6], 0.0f);
  // Seed 1's label point has nothing valid: (0 − 0)/(0 + 1e−5) = 0 everywhere.
  for (int j = 0; j < 300; ++j)
    EXPECT_EQ(l.viewGraspness[300 + static_cast<std::size_t>(j)], 0.0f);
}

TEST(GsnetLabels, RotatedObjectGraspnessAndMatching) {
  const int j = 10, k = 150;
  LabelArrays a({{0, 0, 0}});
  for (int c = 0; c < 12; ++c)
    a.mu(0, j, c) = 0.4f;  // label view j: 12 valid → 0.25 before normalisation
  a.mu(0, j, 40) = 0.9f;
  a.width(0, j, 1) = 0.1f;    // width exactly 0.1 is kept
  a.width(0, j, 2) = 0.101f;  // wider: masked
  a.mu(0, 3, 0) = 0.5f;       // another view, so the maximum is not view j alone
  const Eigen::Matrix3f r = carry(j, k);
  const std::vector<ObjectGraspLabels> objects = {a.view(poseOf(r, Eigen::Vector3f(0, 0, 0.6f)))};
  const std::vector<Eigen::Vector3f> seeds = {{0, 0, 0.6f}};
  const SeedGraspLabels l = assignSeedLabels(objects, seeds);
  ASSERT_EQ(l.viewIndex[0][k], j);
  // Camera-frame template view k now carries label view j's graspness (the maximum).
  EXPECT_FLOAT_EQ(l.viewGraspness[k], 0.25f / (0.25f + 1e-5f));

  const MatchedGraspLabels m = matchTopViews(l, objects, std::vector<int>{k});
  ASSERT_EQ(m.scores.size(), 48u);
  EXPECT_EQ(m.scores[0], 0.4f);
  EXPECT_EQ(m.scores[1], 0.4f);
  EXPECT_EQ(m.scores[2], 0.0f);   // width > 0.1
  EXPECT_EQ(m.scores[12], 0.0f);  // μ = −1 → 0
  EXPECT_EQ(m.scores[40], 0.9f);  // the mask does not apply the 0.6 view threshold
  EXPECT_EQ(m.widths[2], 0.101f);
  const Eigen::Matrix3f want = r * viewpointToMatrix(-templateViews()[j].cast<double>(), 0.0);
  EXPECT_TRUE(m.viewRotations[0].isApprox(want, 1e-6f));
  // The rotated label gripper approaches along −v_k in the camera frame.
  EXPECT_TRUE(m.viewRotations[0].col(0).isApprox(-templateViews()[k], 1e-5f));

  EXPECT_THROW(matchTopViews(l, objects, std::vector<int>{300}), Error);
  EXPECT_THROW(matchTopViews(l, objects, std::vector<int>{}), Error);
}

TEST(GsnetLabels, BadInputs) {
  LabelArrays a({{0, 0, 0}});
  std::vector<ObjectGraspLabels> objects = {a.view(poseOf(Eigen::Matrix3f::Identity(), {0, 0, 0}))};
  objects[0].scores = objects[0].scores.first(100);
  const std::vector<Eigen::Vector3f> seeds = {{0, 0, 0}};
  EXPECT_THROW(assignSeedLabels(objects, seeds), Error);
  EXPECT_THROW(assignSeedLabels({}, seeds), Error);
  EXPECT_TRUE(assignSeedLabels({}, {}).object.empty());
}

TEST(GsnetLabels, ScoreTargetsOverTheBatch) {
  std::vector<float> s0 = {0.0f, 0.2f, 0.4f, 0.8f}, s1 = {0.1f, 0.0f};
  const std::vector<std::span<float>> batch = {s0, s1};
  const ScoreTargetRange r = toScoreTargets(batch);
  EXPECT_EQ(r.uMax, 0.8f);
  EXPECT_EQ(r.uMin, 0.1f);
  EXPECT_EQ(r.positives, 4u);
  const double d = std::log(8.0) + 1e-6;
  EXPECT_EQ(s0[0], 0.0f);
  EXPECT_NEAR(s0[1], std::log(4.0) / d, 1e-6);
  EXPECT_NEAR(s0[2], std::log(2.0) / d, 1e-6);
  EXPECT_EQ(s0[3], 0.0f);  // u_max → log 1 = 0
  EXPECT_NEAR(s1[0], std::log(8.0) / d, 1e-6);
  EXPECT_EQ(s1[1], 0.0f);

  std::vector<float> zeros = {0.0f, 0.0f};
  const std::vector<std::span<float>> none = {zeros};
  EXPECT_EQ(toScoreTargets(none).positives, 0u);
  EXPECT_EQ(zeros, (std::vector<float>{0.0f, 0.0f}));
  std::vector<float> same = {0.3f, 0.3f};
  const std::vector<std::span<float>> one = {same};
  toScoreTargets(one);
  EXPECT_EQ(same, (std::vector<float>{0.0f, 0.0f}));
}

}  // namespace
}  // namespace graspscope::gsnet
