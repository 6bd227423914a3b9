// graspscope: tests/engine/eval/eval_outcomes_test.cpp — evaluateFrame on hand-built frames where
// the collision check, the empty test, force closure or the width clip decides each grasp; every
// count below is worked out from the box lattice of eval_test_frames.h.
#include <gtest/gtest.h>

#include "engine/core/error.h"
#include "tests/engine/eval/eval_test_frames.h"

namespace graspscope {
namespace {
using test::topDown;

// The standard box posed at t0 (a pure translation) and a table 5 mm under its bottom face.
const Eigen::Vector3d t0(0.1, -0.05, 0.6);
Eigen::Vector3d at(double x, double y, double z) {
  return t0 + Eigen::Vector3d(x, y, z);
}

struct BoxOnTable : ::testing::Test {
  EvalModel box = test::standardBox(5);
  EvalFrame frame;
  void SetUp() override {
    frame.objects = {&box};
    frame.poses = {test::translation(t0)};
    for (const auto& p : test::flatTable(-0.025))
      frame.tablePoints.push_back(p + t0);
  }
};

void expectTable(const FrameEvaluation& r, const std::vector<std::array<double, 6>>& want) {
  ASSERT_EQ(r.accuracy.size(), want.size());
  for (std::size_t k = 0; k < want.size(); ++k)
    for (std::size_t j = 0; j < 6; ++j)
      EXPECT_DOUBLE_EQ(r.accuracy[k][j], want[k][j])
          << "k=" << k + 1 << " mu=" << kEvalFrictions[j];
}

TEST_F(BoxOnTable, EachGraspIsDecidedByItsOwnStage) {
  GraspGroup g;
  g.push_back(topDown(at(0, 0, 0.02), 90, 0.08, 0.6, 0.05));  // C: fingers reach the table
  g.push_back(topDown(at(0, 0, 0.02), 35, 0.08, 0.8));        // T: closing 35° off the faces
  g.push_back(topDown(at(0, 0, 0.02), 0, 0.08, 0.9));         // G: across the box
  g.push_back(topDown(at(0, 0.03, 0.037), 0, 0.08, 0.7));     // E: above the box edge
  const FrameEvaluation r = evaluateFrame(g, frame);
  ASSERT_EQ(r.verdicts.size(), 4u);
  EXPECT_EQ(r.input, 4u);
  EXPECT_EQ(r.afterNms, 4u);
  EXPECT_EQ(r.afterCap, 4u);
  EXPECT_EQ(r.evaluated, 4u);
  const GraspEvalVerdict &c = r.verdicts[0], &t = r.verdicts[1], &ok = r.verdicts[2],
                         &e = r.verdicts[3];
  for (const auto& v : r.verdicts) {
    EXPECT_EQ(v.stage, EvalStage::Evaluated);
    EXPECT_EQ(v.object, 0);
    EXPECT_EQ(v.modelId, 5);
    EXPECT_EQ(v.widthClipped, 0);
  }
  // G: 12 top-face points and 8 side-face points lie between the fingers; both jaws meet the
  // x faces head-on (α = 0), so it closes at every μ and scores the smallest, 0.2.
  EXPECT_EQ(ok.outcome, EvalOutcome::Success);
  EXPECT_EQ(ok.innerPoints, 20);
  EXPECT_EQ(ok.leftPoints + ok.rightPoints + ok.bottomPoints, 0);
  EXPECT_EQ(ok.contacts, 2);
  EXPECT_NEAR(ok.angle1, 0, 1e-6);
  EXPECT_NEAR(ok.angle2, 0, 1e-6);
  EXPECT_EQ(ok.forceClosure, (std::array<int, 6>{1, 1, 1, 1, 1, 1}));
  EXPECT_DOUBLE_EQ(ok.score, 0.2);
  EXPECT_EQ(ok.rank, 0);
  // T: α = 35°, inside the cone only from atan(0.8) = 38.7° up (atan(0.6) = 31.0°).
  EXPECT_EQ(t.outcome, EvalOutcome::Success);
  EXPECT_GE(t.innerPoints, 10);
  EXPECT_NEAR(t.angle1, 35 * M_PI / 180, 1e-5);
  EXPECT_NEAR(t.angle2, 35 * M_PI / 180, 1e-5);
  EXPECT_EQ(t.forceClosure, (std::array<int, 6>{0, 0, 0, 1, 1, 1}));
  EXPECT_DOUBLE_EQ(t.score, 0.8);
  EXPECT_EQ(t.rank, 1);
  // E: only the top face's y = 0.025 row (6 points) is inside the 2 cm height band.
  EXPECT_EQ(e.outcome, EvalOutcome::Empty);
  EXPECT_EQ(e.innerPoints, 6);
  EXPECT_EQ(e.leftPoints + e.rightPoints + e.bottomPoints, 0);
  EXPECT_EQ(e.forceClosure, (std::array<int, 6>{-1, -1, -1, -1, -1, -1}));
  EXPECT_DOUBLE_EQ(e.score, -1);
  EXPECT_EQ(e.rank, 2);
  // C: each finger (|y| in 4–5 cm, |x| < 1 cm, down to 3 cm below the box top) holds 2 × 4 of
  // the table's points; nothing of the box, nothing under the palm.
  EXPECT_EQ(c.outcome, EvalOutcome::Collision);
  EXPECT_EQ(c.leftPoints, 8);
  EXPECT_EQ(c.rightPoints, 8);
  EXPECT_EQ(c.bottomPoints, 0);
  EXPECT_EQ(c.tablePoints, 16);
  EXPECT_EQ(c.ownObjectPoints, 0);
  EXPECT_EQ(c.otherObjectPoints, 0);
  EXPECT_DOUBLE_EQ(c.score, -1);
  EXPECT_EQ(c.rank, 3);

  // Ranked G (0.2), T (0.8), E, C: μ ≤ 0.6 columns count G only, μ ≥ 0.8 columns G and T.
  expectTable(r, test::expectedAccuracy({0.2, 0.8, -1, -1}));
  EXPECT_DOUBLE_EQ(r.accuracy[0][0], 1.0);
  EXPECT_DOUBLE_EQ(r.accuracy[1][0], 0.5);
  EXPECT_DOUBLE_EQ(r.accuracy[1][3], 1.0);
  EXPECT_DOUBLE_EQ(r.accuracy[3][5], 0.5);
  EXPECT_DOUBLE_EQ(r.accuracy[49][2], 1.0 / 50);
  EXPECT_DOUBLE_EQ(r.accuracy[49][4], 2.0 / 50);
  // By hand: AP0.4 = H50/50, AP0.8 = (1 + Σ_{k=2..50} 2/k)/50 = (2·H50 − 1)/50, AP their
  // mean over three columns each = (3·H50 − 1)/100, with H50 = 4.499205338.
  const double h50 = test::harmonic(50);
  EXPECT_NEAR(r.ap04, h50 / 50, 1e-12);
  EXPECT_NEAR(r.ap08, (2 * h50 - 1) / 50, 1e-12);
  EXPECT_NEAR(r.ap, (3 * h50 - 1) / 100, 1e-12);
  EXPECT_NEAR(r.ap04, 0.0899841, 1e-7);
  EXPECT_NEAR(r.ap08, 0.1599682, 1e-7);
  EXPECT_NEAR(r.ap, 0.1249762, 1e-7);
}

TEST_F(BoxOnTable, VerdictsDoNotDependOnWhereTheCameraIs) {
  // The same four grasps, box and table seen from a camera turned and moved: the object pose,
  // the table and the grasps all carry the motion, and every verdict stays the same.
  GraspGroup g;
  g.push_back(topDown(at(0, 0, 0.02), 90, 0.08, 0.6, 0.05));
  g.push_back(topDown(at(0, 0, 0.02), 35, 0.08, 0.8));
  g.push_back(topDown(at(0, 0, 0.02), 0, 0.08, 0.9));
  g.push_back(topDown(at(0, 0.03, 0.037), 0, 0.08, 0.7));
  Eigen::Matrix4d motion = test::translation({-0.2, 0.3, 0.1});
  motion.block<3, 3>(0, 0) =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  EvalFrame moved = frame;
  moved.poses[0] = motion * frame.poses[0];
  for (auto& p : moved.tablePoints)
    p = motion.block<3, 3>(0, 0) * p + motion.block<3, 1>(0, 3);
  GraspGroup gm;
  for (const Grasp& x : g)
    gm.push_back(transformed(x, motion));
  const FrameEvaluation a = evaluateFrame(g, frame), b = evaluateFrame(gm, moved);
  ASSERT_EQ(b.verdicts.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    const GraspEvalVerdict &x = a.verdicts[i], &y = b.verdicts[i];
    EXPECT_EQ(y.outcome, x.outcome) << i;
    EXPECT_EQ(y.score, x.score) << i;
    EXPECT_EQ(y.rank, x.rank) << i;
    EXPECT_EQ(y.innerPoints, x.innerPoints) << i;
    EXPECT_EQ(y.tablePoints, x.tablePoints) << i;
    EXPECT_EQ(y.forceClosure, x.forceClosure) << i;
    EXPECT_NEAR(y.angle1, x.angle1, 1e-5) << i;
    EXPECT_NEAR(y.objectDistance, x.objectDistance, 1e-12) << i;
  }
  EXPECT_EQ(b.verdicts[1].score, 0.8);
  EXPECT_EQ(b.accuracy, a.accuracy);
}

TEST_F(BoxOnTable, WidthsAreClippedBeforeTheyAreChecked) {
  // A 14 cm wide box beside the standard one: 15 cm would pass over it, the clipped 10 cm
  // puts the fingers on its top face (x = ±0.055, y = ±0.005: two points each).
  EvalModel wide = test::boxModel(2, Eigen::Vector3d(0.14, 0.06, 0.04));
  frame.objects.push_back(&wide);
  frame.poses.push_back(test::translation(at(0.3, 0, 0)));
  GraspGroup g;
  g.push_back(topDown(at(0, 0, 0.02), 0, 0.15, 0.9));    // → 0.1, still across the 6 cm box
  g.push_back(topDown(at(0.3, 0, 0.02), 0, 0.15, 0.8));  // → 0.1, on the wide box
  g.push_back(topDown(at(0, 0, 0.02), 90, -0.01, 0.7));  // → 0, fingers in the box top
  const FrameEvaluation r = evaluateFrame(g, frame);
  ASSERT_EQ(r.evaluated, 3u);
  const auto& v = r.verdicts;
  EXPECT_EQ(v[0].widthClipped, 1);
  EXPECT_EQ(v[1].widthClipped, 1);
  EXPECT_EQ(v[2].widthClipped, -1);
  EXPECT_EQ(v[0].outcome, EvalOutcome::Success);
  EXPECT_DOUBLE_EQ(v[0].score, 0.2);
  EXPECT_EQ(v[1].object, 1);
  EXPECT_EQ(v[1].outcome, EvalOutcome::Collision);
  EXPECT_EQ(v[1].leftPoints, 2);
  EXPECT_EQ(v[1].rightPoints, 2);
  EXPECT_EQ(v[1].ownObjectPoints, 4);
  EXPECT_EQ(v[1].tablePoints + v[1].otherObjectPoints, 0);
  EXPECT_EQ(v[2].object, 0);
  EXPECT_EQ(v[2].outcome, EvalOutcome::Collision);
  EXPECT_EQ(v[2].leftPoints, 2);
  EXPECT_EQ(v[2].rightPoints, 2);
  EXPECT_EQ(v[2].innerPoints, 0);
  EXPECT_EQ(v[2].ownObjectPoints, 4);
  // The input group is not modified; only the evaluation's copy is clipped.
  EXPECT_DOUBLE_EQ(g[1].width, 0.15);

  // Without the clip (max width 0.2) the wide box's grasp closes.
  EvalOptions loose;
  loose.maxWidth = 0.2;
  const FrameEvaluation u = evaluateFrame(g, frame, loose);
  EXPECT_EQ(u.verdicts[1].widthClipped, 0);
  EXPECT_EQ(u.verdicts[1].outcome, EvalOutcome::Success);

  // One success at rank 1: every column is 1/k; AP = AP0.8 = AP0.4 = H50/50.
  expectTable(r, test::expectedAccuracy({0.2, -1, -1}));
  EXPECT_NEAR(r.ap, test::harmonic(50) / 50, 1e-12);
  EXPECT_NEAR(r.ap08, r.ap, 1e-15);
  EXPECT_NEAR(r.ap04, r.ap, 1e-15);
}

TEST_F(BoxOnTable, APalmPushedIntoTheBoxCollidesThroughItsBottomPlate) {
  // Grasp point 2.4 cm under the top face: the top face lies in the palm's slab 2–3 cm behind
  // the grasp point (|y| < 1 cm: 2 × 6 points); the fingers pass beside the box and stop 1 mm
  // above the table.
  const FrameEvaluation r = evaluateFrame({topDown(at(0, 0, -0.004), 0, 0.08, 0.9)}, frame);
  const GraspEvalVerdict& v = r.verdicts.at(0);
  EXPECT_EQ(v.outcome, EvalOutcome::Collision);
  EXPECT_EQ(v.bottomPoints, 12);
  EXPECT_EQ(v.leftPoints + v.rightPoints, 0);
  EXPECT_EQ(v.ownObjectPoints, 12);
  EXPECT_EQ(v.tablePoints, 0);
  EXPECT_EQ(r.ap, 0);
}

TEST_F(BoxOnTable, AnEmptyGroupScoresAllZeros) {
  const FrameEvaluation r = evaluateFrame({}, frame);
  ASSERT_EQ(r.accuracy.size(), 50u);
  for (const auto& row : r.accuracy)
    EXPECT_EQ(row, (std::array<double, 6>{}));
  EXPECT_EQ(r.ap, 0);
  EXPECT_EQ(r.ap08, 0);
  EXPECT_EQ(r.ap04, 0);
  EXPECT_TRUE(r.verdicts.empty());
  EXPECT_EQ(r.input + r.afterNms + r.afterCap + r.evaluated, 0u);

  EvalOptions top5;
  top5.topK = 5;
  EXPECT_EQ(evaluateFrame({}, frame, top5).accuracy.size(), 5u);
}

TEST(EvaluateFrame, RefusesAFrameWithoutObjects) {
  GraspGroup g{topDown({0, 0, 0}, 0, 0.05, 1)};
  EXPECT_THROW(evaluateFrame(g, EvalFrame{}), Error);
  EvalModel empty;
  EvalFrame f;
  f.objects = {&empty};
  f.poses = {Eigen::Matrix4d::Identity()};
  EXPECT_THROW(evaluateFrame(g, f), Error);
}

}  // namespace
}  // namespace graspscope
