// graspscope: tests/engine/eval/grasp_explanation_test.cpp — explainGrasp on the hand-built box
// frame of eval_outcomes_test (every count worked out there) and on the eval_parity fixture: the
// points behind each count, the suppressing grasp, the place in the object's list, the smallest
// closing μ and the AP each ranked position earned or lost.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/error.h"
#include "engine/eval/grasp_explanation.h"
#include "engine/grasp/grasp_nms.h"
#include "io/dataset/eval_dataset.h"
#include "io/dataset/graspnet_layout.h"
#include "tests/engine/eval/eval_test_frames.h"
#include "tests/support/test_paths.h"

namespace graspscope {
namespace {
using test::topDown;

const Eigen::Vector3d t0(0.1, -0.05, 0.6);
Eigen::Vector3d at(double x, double y, double z) {
  return t0 + Eigen::Vector3d(x, y, z);
}

struct ExplainBox : ::testing::Test {
  EvalModel box = test::standardBox(5);
  EvalFrame frame;
  GraspGroup grasps;
  void SetUp() override {
    frame.objects = {&box};
    frame.poses = {test::translation(t0)};
    for (const auto& p : test::flatTable(-0.025))
      frame.tablePoints.push_back(p + t0);
    grasps.push_back(topDown(at(0, 0, 0.02), 90, 0.08, 0.6, 0.05));  // C: fingers on the table
    grasps.push_back(topDown(at(0, 0, 0.02), 35, 0.08, 0.8));        // T: closes from μ 0.8
    grasps.push_back(topDown(at(0, 0, 0.02), 0, 0.08, 0.9));         // G: closes at μ 0.2
    grasps.push_back(topDown(at(0, 0.03, 0.037), 0, 0.08, 0.7));     // E: empty
  }
  GraspExplanation explain(std::size_t row) const {
    return explainGrasp(grasps, frame, evaluateFrame(grasps, frame), row);
  }
};

// Where a point lies in the gripper's frame (x approach, y closing, z height).
Eigen::Vector3d local(const Grasp& g, const Eigen::Vector3d& p) {
  return g.rotation.transpose() * (p - g.translation);
}

TEST_F(ExplainBox, ACollisionShowsEveryTablePointInsideEachFinger) {
  const GraspExplanation x = explain(0);
  EXPECT_EQ(x.verdict.outcome, EvalOutcome::Collision);
  int left = 0, right = 0;
  for (const ExplainedHit& h : x.hits) {
    EXPECT_EQ(h.object, -1);  // the table
    const Eigen::Vector3d q = local(x.evaluated, h.point);
    EXPECT_LT(std::abs(q.z()), 0.01);
    EXPECT_GT(q.x(), -0.02);
    EXPECT_LT(q.x(), 0.05);
    if (h.part == EvalGripperPart::LeftFinger) {
      ++left;
      EXPECT_LT(q.y(), -0.04);
      EXPECT_GT(q.y(), -0.05);
    } else {
      ASSERT_EQ(h.part, EvalGripperPart::RightFinger);
      ++right;
      EXPECT_GT(q.y(), 0.04);
      EXPECT_LT(q.y(), 0.05);
    }
  }
  EXPECT_EQ(left, 8);  // 2 × 4 table points per finger (eval_outcomes_test)
  EXPECT_EQ(right, 8);
  EXPECT_FALSE(x.minMu);
  // Rank 4 of K = 50: w_4 = (H50 − H3)/50, lost at every μ.
  const double w4 = (test::harmonic(50) - test::harmonic(3)) / 50;
  EXPECT_NEAR(x.rankWeight, w4, 1e-15);
  EXPECT_DOUBLE_EQ(x.apContribution, 0);
  EXPECT_NEAR(x.apLost, w4, 1e-15);
  EXPECT_EQ(x.lossCause, LossCause::Collision);
}

TEST_F(ExplainBox, ForceClosureGivesTheSmallestClosingMuAndTheApEarnedPerMu) {
  const double h50 = test::harmonic(50);
  const GraspExplanation g = explain(2);  // rank 1: w_1 = H50/50, earned at all six μ
  ASSERT_TRUE(g.minMu);
  EXPECT_DOUBLE_EQ(*g.minMu, 0.2);
  EXPECT_NEAR(g.apContribution, h50 / 50, 1e-15);
  EXPECT_DOUBLE_EQ(g.apLost, 0);
  EXPECT_FALSE(g.lossCause);
  EXPECT_TRUE(g.hits.empty());
  EXPECT_EQ(g.innerPoints.size(), 20u);   // 12 top-face + 8 side-face points
  const GraspExplanation t = explain(1);  // rank 2: w_2 = (H50 − 1)/50, earned at μ ≥ 0.8
  ASSERT_TRUE(t.minMu);
  EXPECT_DOUBLE_EQ(*t.minMu, 0.8);
  const double w2 = (h50 - 1) / 50;
  for (std::size_t j = 0; j < 6; ++j)
    EXPECT_NEAR(t.earnedPerMu[j], j < 3 ? 0.0 : w2, 1e-15) << "mu " << kEvalFrictions[j];
  EXPECT_NEAR(t.apContribution, w2 / 2, 1e-15);
  EXPECT_NEAR(t.apLost, w2 / 2, 1e-15);
  EXPECT_EQ(t.lossCause, LossCause::NoForceClosure);
  EXPECT_NEAR(t.verdict.angle1, 35 * M_PI / 180, 1e-5);
  EXPECT_LT(t.coneHalfAngles[2], t.verdict.angle1);  // atan 0.6 = 31.0° < 35°
  EXPECT_GT(t.coneHalfAngles[3], t.verdict.angle1);  // atan 0.8 = 38.7°
  // The four positions' contributions add up to the frame's AP.
  const FrameEvaluation e = evaluateFrame(grasps, frame);
  double sum = 0;
  for (std::size_t r = 0; r < grasps.size(); ++r)
    sum += explainGrasp(grasps, frame, e, r).apContribution;
  EXPECT_NEAR(sum, e.ap, 1e-15);
}

TEST_F(ExplainBox, AnEmptyGraspListsThePointsBetweenItsFingers) {
  const GraspExplanation e = explain(3);
  EXPECT_EQ(e.verdict.outcome, EvalOutcome::Empty);
  ASSERT_EQ(e.innerPoints.size(), 6u);  // the top face's y = 0.025 row
  for (const Eigen::Vector3d& p : e.innerPoints)
    EXPECT_NEAR(p.y() - t0.y(), 0.025, 1e-9);
  EXPECT_EQ(e.lossCause, LossCause::Empty);
}

TEST_F(ExplainBox, NmsNamesTheGraspThatSuppressedIt) {
  // G turned 10° and moved 5 mm, scored below it.
  grasps.push_back(topDown(at(0.005, 0, 0.02), 10, 0.08, 0.85));
  const GraspExplanation x = explain(4);
  EXPECT_EQ(x.verdict.stage, EvalStage::RemovedByNms);
  EXPECT_EQ(x.suppressedBy, 2);
  EXPECT_NEAR(x.suppressorDistance, 0.005, 1e-12);
  EXPECT_NEAR(x.suppressorAngle, 10 * M_PI / 180, 1e-9);
  EXPECT_DOUBLE_EQ(x.rankWeight, 0);
  EXPECT_FALSE(x.lossCause);
  EXPECT_EQ(explain(2).suppressedBy, -1);
  EXPECT_EQ(explain(2).objectPlace, 0);  // the best of the box's four survivors
  EXPECT_EQ(explain(2).objectCandidates, 4u);
}

TEST_F(ExplainBox, ARowOutOfRangeNamesTheRowCount) {
  try {
    explain(4);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("the frame has 4 grasps (rows 0–3)"), std::string::npos)
        << e.what();
  }
}

// On graspnetAPI's fixture: each count has exactly its points behind it, and each grasp NMS
// removed names a kept grasp that scores at least as high, inside both thresholds.
TEST(GraspExplanation, EveryCountOfTheParityDumpsHasItsPoints) {
  GRASPSCOPE_REQUIRE_FIXTURES();
  const auto dir = test::fixturesDir() / "eval_parity";
  const io::GraspNetLayout layout((dir / "dataset").string());
  const io::EvalSceneModels models(layout, 0, "kinect", EvalOptions{});
  const EvalFrame frame = models.frame(0);
  const GraspGroup dump = io::readDump(io::dumpPath((dir / "dumps/pert").string(), 0, "kinect", 0));
  const FrameEvaluation e = evaluateFrame(dump, frame);
  std::size_t suppressed = 0, checked = 0;
  for (std::size_t row = 0; row < dump.size(); ++row) {
    const GraspExplanation x = explainGrasp(dump, frame, e, row);
    const GraspEvalVerdict& v = e.verdicts[row];
    EXPECT_EQ(x.verdict.score, v.score);
    if (v.stage == EvalStage::RemovedByNms) {
      ASSERT_GE(x.suppressedBy, 0) << row;
      const std::size_t s = static_cast<std::size_t>(x.suppressedBy);
      EXPECT_NE(e.verdicts[s].stage, EvalStage::RemovedByNms) << row;
      EXPECT_GE(dump[s].score, dump[row].score);
      EXPECT_LT(x.suppressorDistance, 0.03);
      EXPECT_LT(x.suppressorAngle, 30 * M_PI / 180);
      ++suppressed;
      continue;
    }
    EXPECT_EQ(x.suppressedBy, -1);
    EXPECT_GE(x.objectPlace, 0);
    EXPECT_EQ(v.stage == EvalStage::RemovedByObjectCap, x.objectPlace >= 10) << row;
    if (v.stage != EvalStage::Evaluated) continue;
    int parts[3] = {0, 0, 0};
    for (const ExplainedHit& h : x.hits)
      ++parts[static_cast<int>(h.part)];
    EXPECT_EQ(parts[0], v.leftPoints);
    EXPECT_EQ(parts[1], v.rightPoints);
    EXPECT_EQ(parts[2], v.bottomPoints);
    EXPECT_EQ(static_cast<int>(x.innerPoints.size()), v.innerPoints);
    ++checked;
  }
  EXPECT_EQ(checked, e.evaluated);
  EXPECT_EQ(suppressed, dump.size() - e.afterNms);
}

}  // namespace
}  // namespace graspscope
