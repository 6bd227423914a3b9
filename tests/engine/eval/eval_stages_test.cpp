// graspscope: tests/engine/eval/eval_stages_test.cpp — the stages of evaluateFrame that drop grasps
// before they are checked (NMS, per-object cap, top-K cut) and the object assignment.
#include <gtest/gtest.h>

#include "tests/engine/eval/eval_test_frames.h"

namespace graspscope {
namespace {
using test::topDown;

// The μ graspnetAPI gives a top-down grasp through the centre of a box, closing at yaw θ: the
// jaws meet the faces at α = θ folded to [0°, 45°]; the score is the smallest μ with
// α ≤ atan μ (atan 0.2 … 1.2 = 11.3°, 21.8°, 31.0°, 38.7°, 45.0°, 50.2°).
double muOfYaw(double yawDeg) {
  double a = std::fmod(yawDeg, 90.0);
  a = std::min(a, 90.0 - a);
  for (double mu : kEvalFrictions)
    if (a * M_PI / 180 <= std::atan(mu)) return mu;
  return -1;
}

TEST(EvalStages, NmsRemovesTheLowerScoredDuplicateWhereverItIs) {
  const EvalModel box = test::standardBox(4);
  EvalFrame f;
  f.objects = {&box};
  f.poses = {test::translation({0, 0, 0.5})};
  // 1 cm and 5° apart (NMS: 3 cm and 30°); the weaker one comes first in the input.
  GraspGroup g{topDown({0, 0, 0.52}, 0, 0.08, 0.5), topDown({0.01, 0, 0.52}, 5, 0.09, 0.9)};
  const FrameEvaluation r = evaluateFrame(g, f);
  EXPECT_EQ(r.afterNms, 1u);
  EXPECT_EQ(r.evaluated, 1u);
  const GraspEvalVerdict &gone = r.verdicts[0], &kept = r.verdicts[1];
  EXPECT_EQ(gone.stage, EvalStage::RemovedByNms);
  EXPECT_EQ(gone.outcome, EvalOutcome::NotEvaluated);
  EXPECT_EQ(gone.object, -1);
  EXPECT_EQ(gone.rank, -1);
  EXPECT_DOUBLE_EQ(gone.score, -1);
  EXPECT_EQ(kept.stage, EvalStage::Evaluated);
  EXPECT_EQ(kept.outcome, EvalOutcome::Success);
  EXPECT_DOUBLE_EQ(kept.score, 0.2);
  EXPECT_EQ(kept.rank, 0);
  // One success at rank 1 in every column: precision 1/k, AP = H50 / 50 = 0.0899841.
  for (std::size_t k = 0; k < 50; ++k)
    for (std::size_t j = 0; j < 6; ++j)
      ASSERT_DOUBLE_EQ(r.accuracy[k][j], 1.0 / static_cast<double>(k + 1));
  EXPECT_NEAR(r.ap, 0.0899841, 1e-7);
  EXPECT_NEAR(r.ap08, r.ap, 1e-15);
  EXPECT_NEAR(r.ap04, r.ap, 1e-15);
}

TEST(EvalStages, EachObjectKeepsItsTenBestGrasps) {
  const EvalModel box = test::standardBox(4);
  EvalFrame f;
  f.objects = {&box};
  f.poses = {test::translation({0, 0, 0.5})};
  // 11 grasps through the centre, yaws 360°/11 = 32.7° apart (NMS never merges them), scores
  // 0.95 − 0.05·k. The weakest (k = 10) is first in the input and is the one capped.
  GraspGroup g;
  std::vector<double> mus;
  for (int k : {10, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9}) {
    g.push_back(topDown({0, 0, 0.52}, k * 360.0 / 11, 0.09, 0.95 - 0.05 * k));
    if (k < 10) mus.push_back(muOfYaw(k * 360.0 / 11));
  }
  EXPECT_EQ(mus, (std::vector<double>{0.2, 0.8, 0.6, 0.2, 1.0, 0.4, 0.4, 1.0, 0.2, 0.6}));
  const FrameEvaluation r = evaluateFrame(g, f);
  EXPECT_EQ(r.afterNms, 11u);
  EXPECT_EQ(r.afterCap, 10u);
  EXPECT_EQ(r.evaluated, 10u);
  EXPECT_EQ(r.verdicts[0].stage, EvalStage::RemovedByObjectCap);
  EXPECT_EQ(r.verdicts[0].object, 0);  // assigned, then capped
  EXPECT_EQ(r.verdicts[0].outcome, EvalOutcome::NotEvaluated);
  EXPECT_EQ(r.verdicts[0].rank, -1);
  for (std::size_t i = 1; i < 11; ++i) {
    EXPECT_EQ(r.verdicts[i].stage, EvalStage::Evaluated) << i;
    EXPECT_EQ(r.verdicts[i].outcome, EvalOutcome::Success) << i;
    EXPECT_EQ(r.verdicts[i].rank, static_cast<int>(i) - 1) << i;
    EXPECT_DOUBLE_EQ(r.verdicts[i].score, mus[i - 1]) << i;
  }
  const auto want = test::expectedAccuracy(mus);
  for (std::size_t k = 0; k < 50; ++k)
    for (std::size_t j = 0; j < 6; ++j)
      EXPECT_DOUBLE_EQ(r.accuracy[k][j], want[k][j]) << k << " " << j;
  // At k = 10: μ ≤ 0.2 three, ≤ 0.4 five, ≤ 0.6 seven, ≤ 0.8 eight, ≤ 1.0 and 1.2 all ten.
  EXPECT_EQ(r.accuracy[9], (std::array<double, 6>{0.3, 0.5, 0.7, 0.8, 1.0, 1.0}));
  EXPECT_DOUBLE_EQ(r.accuracy[49][3], 8.0 / 50);
  // AP0.4 by hand: Σ_k (successes ≤ 0.4 among the first k)/k over k = 1..50, / 50.
  const double h = test::harmonic(50) - test::harmonic(10);
  const double ap04 = (1 + 0.5 + 1.0 / 3 + 2.0 / 4 + 2.0 / 5 + 3.0 / 6 + 4.0 / 7 + 4.0 / 8 +
                       5.0 / 9 + 5.0 / 10 + 5 * h) /
                      50;
  EXPECT_NEAR(r.ap04, ap04, 1e-12);
}

// Six boxes 15 cm apart, ten grasps on each (yaws 36° apart): 60 candidates for the top 50.
struct SixBoxes : ::testing::Test {
  std::vector<EvalModel> boxes;
  EvalFrame frame;
  GraspGroup grasps;
  void SetUp() override {
    for (int b = 0; b < 6; ++b)
      boxes.push_back(test::standardBox(10 + b));
    for (int b = 0; b < 6; ++b) {
      frame.objects.push_back(&boxes[static_cast<std::size_t>(b)]);
      frame.poses.push_back(test::translation({0.15 * b, 0, 0.5}));
    }
    // Grasp (box b, yaw k) has the r = 6k + b-th best score 0.99 − 0.01·r; input order is by
    // box, so the input order is not the score order.
    for (int b = 0; b < 6; ++b)
      for (int k = 0; k < 10; ++k)
        grasps.push_back(topDown({0.15 * b, 0, 0.52}, 36.0 * k, 0.09, 0.99 - 0.01 * (6 * k + b)));
  }
  std::size_t index(int box, int k) const { return static_cast<std::size_t>(10 * box + k); }
};

TEST_F(SixBoxes, TheTopFiftyCutDropsTheRest) {
  const FrameEvaluation r = evaluateFrame(grasps, frame);
  EXPECT_EQ(r.afterCap, 60u);
  EXPECT_EQ(r.evaluated, 50u);
  std::vector<double> mus(50, 0);
  for (int b = 0; b < 6; ++b)
    for (int k = 0; k < 10; ++k) {
      const GraspEvalVerdict& v = r.verdicts[index(b, k)];
      const int rank = 6 * k + b;
      EXPECT_EQ(v.object, b);
      EXPECT_EQ(v.modelId, 10 + b);
      if (rank >= 50) {
        EXPECT_EQ(v.stage, EvalStage::RemovedByTopK) << b << " " << k;
        EXPECT_EQ(v.rank, -1);
        continue;
      }
      EXPECT_EQ(v.stage, EvalStage::Evaluated) << b << " " << k;
      EXPECT_EQ(v.rank, rank);
      EXPECT_DOUBLE_EQ(v.score, muOfYaw(36.0 * k)) << b << " " << k;
      mus[static_cast<std::size_t>(rank)] = muOfYaw(36.0 * k);
    }
  const auto want = test::expectedAccuracy(mus);
  for (std::size_t k = 0; k < 50; ++k)
    for (std::size_t j = 0; j < 6; ++j)
      EXPECT_DOUBLE_EQ(r.accuracy[k][j], want[k][j]) << k << " " << j;
  // Yaw k's μ: 0.2 for k = 0, 5; 0.4 for k = 2, 3, 7, 8; 0.8 for k = 1, 4, 6, 9. At k = 50
  // (yaws 0–7 of all boxes and yaw 8 of boxes 0, 1): 12, 12 + 20 = 32 and 50 successes.
  EXPECT_EQ(r.accuracy[49], (std::array<double, 6>{12 / 50., 32 / 50., 32 / 50., 1, 1, 1}));
}

TEST_F(SixBoxes, GraspsTiedWithTheFiftiethAreAllKept) {
  // Ranks 49, 50 and 51 (yaw 8 of boxes 1, 2, 3) share one score: min_score is the 50th
  // best, and every grasp scoring at least that stays (52 evaluated).
  const GraspGroup untied = grasps;
  const double tie = grasps[index(1, 8)].score;
  grasps[index(2, 8)].score = tie;
  grasps[index(3, 8)].score = tie;
  const FrameEvaluation r = evaluateFrame(grasps, frame);
  EXPECT_EQ(r.evaluated, 52u);
  int removed = 0;
  for (const auto& v : r.verdicts)
    removed += v.stage == EvalStage::RemovedByTopK ? 1 : 0;
  EXPECT_EQ(removed, 8);
  // Ties rank where np.argsort(-score) puts them over the per-object lists concatenated in
  // object order; numpy's introsort is not stable, and here it reverses objects 1, 2, 3.
  EXPECT_EQ(r.verdicts[index(1, 8)].rank, 51);
  EXPECT_EQ(r.verdicts[index(2, 8)].rank, 50);
  EXPECT_EQ(r.verdicts[index(3, 8)].rank, 49);
  EXPECT_EQ(r.verdicts[index(4, 8)].stage, EvalStage::RemovedByTopK);
  // Only the first 50 count, so the table equals the one without the tie.
  const FrameEvaluation u = evaluateFrame(untied, frame);
  EXPECT_EQ(u.evaluated, 50u);
  EXPECT_EQ(r.accuracy, u.accuracy);
  EXPECT_EQ(r.ap, u.ap);
}

TEST(EvalStages, EachGraspGoesToTheObjectOfItsNearestModelPoint) {
  const EvalModel a = test::standardBox(7);
  const EvalModel b = test::boxModel(3, Eigen::Vector3d(0.04, 0.08, 0.04));
  EvalFrame f;
  // B turned 90° about z: its 8 cm side runs along the camera's x. A appears twice.
  Eigen::Matrix4d poseB = test::translation({0.2, 0, 0.5});
  poseB.block<3, 3>(0, 0) = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).matrix();
  f.objects = {&a, &b, &a};
  f.poses = {test::translation({0, 0, 0.5}), poseB, test::translation({0, 0.3, 0.5})};
  GraspGroup g;
  // 1 cm above B's model point (0.015, 0.035, 0.02), which the pose puts at (0.165, 0.015).
  g.push_back(topDown({0.165, 0.015, 0.53}, 0, 0.05, 0.9));
  // Half a metre out on A's side: A's x = −0.03 face is nearest.
  g.push_back(topDown({-0.5, 0, 0.5}, 0, 0.05, 0.8));
  // Between A (face at x = 0.03) and B (face at x = 0.16), 6 cm from B and 7 cm from A.
  g.push_back(topDown({0.1, 0, 0.5}, 0, 0.05, 0.7));
  // On the second copy of A.
  g.push_back(topDown({0, 0.3, 0.53}, 0, 0.05, 0.6));
  const FrameEvaluation r = evaluateFrame(g, f);
  const auto& v = r.verdicts;
  EXPECT_EQ(v[0].object, 1);
  EXPECT_EQ(v[0].modelId, 3);
  EXPECT_NEAR(v[0].objectDistance, 0.01, 1e-12);
  EXPECT_EQ(v[1].object, 0);
  EXPECT_EQ(v[1].modelId, 7);
  EXPECT_NEAR(v[1].objectDistance, std::sqrt(0.47 * 0.47 + 2 * 0.005 * 0.005), 1e-12);
  EXPECT_EQ(v[2].object, 1);
  EXPECT_NEAR(v[2].objectDistance, std::sqrt(0.06 * 0.06 + 2 * 0.005 * 0.005), 1e-12);
  EXPECT_EQ(v[3].object, 2);
  EXPECT_EQ(v[3].modelId, 7);
  EXPECT_NEAR(v[3].objectDistance, std::sqrt(0.01 * 0.01 + 2 * 0.005 * 0.005), 1e-12);
  // However far, every grasp is assigned and evaluated (the far one finds nothing: empty).
  EXPECT_EQ(r.evaluated, 4u);
  EXPECT_EQ(v[1].outcome, EvalOutcome::Empty);
  EXPECT_EQ(v[1].innerPoints, 0);
}

}  // namespace
}  // namespace graspscope
