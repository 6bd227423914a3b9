// graspscope: tests/engine/eval/grasp_matching_test.cpp — matching two runs' ranked grasps of a
// frame, worked out by hand: the object, both thresholds, one to one, the nearest first, and the
// transitions counted from the pairs.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "engine/core/error.h"
#include "engine/eval/grasp_matching.h"

namespace graspscope {
namespace {

RankedGrasp ranked(int rank, int model, GraspState state, Eigen::Vector3d t, double yawDeg = 0) {
  RankedGrasp r;
  r.rank = rank;
  r.row = static_cast<std::size_t>(10 + rank);
  r.modelId = model;
  r.state = state;
  r.grasp.translation = t;
  r.grasp.rotation = Eigen::AngleAxisd(yawDeg * M_PI / 180, Eigen::Vector3d::UnitZ()).matrix();
  return r;
}

TEST(GraspMatching, SameObjectWithinBothThresholdsNearestFirstOneToOne) {
  using S = GraspState;
  const std::vector<RankedGrasp> a = {
      ranked(0, 1, S::Success, {0, 0, 0}),       // B0 at 1 cm, B1 at 0.5 cm: takes B1
      ranked(1, 1, S::Success, {0.004, 0, 0}),   // B1 taken, B0 at 1.4 cm: takes B0
      ranked(2, 2, S::Collision, {0.2, 0, 0}),   // only B2 is near, another object: gone
      ranked(3, 3, S::Empty, {0.5, 0, 0}),       // B3 turned 40° (no), B5 1 cm and 29°: B5
      ranked(4, 4, S::NoContact, {0.8, 0, 0})};  // B4 3 cm away, not closer: gone
  const std::vector<RankedGrasp> b = {ranked(0, 1, S::Collision, {-0.01, 0, 0}),
                                      ranked(1, 1, S::Success, {0.005, 0, 0}),
                                      ranked(2, 5, S::Success, {0.2, 0, 0}),
                                      ranked(3, 3, S::Empty, {0.5, 0, 0}, 40),
                                      ranked(4, 4, S::NoForceClosure, {0.8 + 0.03, 0, 0}),
                                      ranked(5, 3, S::Success, {0.51, 0, 0}, 29)};
  const std::vector<GraspPair> pairs = matchRankedGrasps(a, b);
  // Matched in A's rank order, then A's unmatched, then B's unmatched in B's rank order.
  const std::vector<std::pair<int, int>> want = {{0, 1},  {1, 0},  {3, 5},  {2, -1},
                                                 {4, -1}, {-1, 2}, {-1, 3}, {-1, 4}};
  ASSERT_EQ(pairs.size(), want.size());
  for (std::size_t k = 0; k < want.size(); ++k) {
    EXPECT_EQ(pairs[k].a, want[k].first) << k;
    EXPECT_EQ(pairs[k].b, want[k].second) << k;
  }
  const GraspTransitions t = countTransitions(a, b, pairs);
  GraspTransitions expected;
  const auto at = [](S s) { return static_cast<std::size_t>(s); };
  expected.matched[at(S::Success)][at(S::Success)] = 1;    // A0 → B1
  expected.matched[at(S::Success)][at(S::Collision)] = 1;  // A1 → B0
  expected.matched[at(S::Empty)][at(S::Success)] = 1;      // A3 → B5
  expected.gone[at(S::Collision)] = 1;                     // A2
  expected.gone[at(S::NoContact)] = 1;                     // A4
  expected.added[at(S::Success)] = 1;                      // B2
  expected.added[at(S::Empty)] = 1;                        // B3
  expected.added[at(S::NoForceClosure)] = 1;               // B4
  EXPECT_EQ(t, expected);
  EXPECT_EQ(t.matchedCount(), 3u);
  EXPECT_EQ(t.changedCount(), 2u);
  EXPECT_EQ(t.goneCount(), 2u);
  EXPECT_EQ(t.addedCount(), 3u);
  GraspTransitions twice = t;
  twice.add(t);
  EXPECT_EQ(twice.changedCount(), 4u);
}

TEST(GraspMatching, ARunMatchedWithItselfKeepsEveryGraspAndState) {
  std::vector<RankedGrasp> a;
  for (int k = 0; k < 6; ++k)  // 1 cm apart on one object: each nearest to itself
    a.push_back(ranked(k, 7, static_cast<GraspState>(k % 5), {0.01 * k, 0, 0}));
  const GraspTransitions t = countTransitions(a, a, matchRankedGrasps(a, a));
  EXPECT_EQ(t.matchedCount(), 6u);
  EXPECT_EQ(t.changedCount(), 0u);
  EXPECT_EQ(t.goneCount() + t.addedCount(), 0u);
}

TEST(GraspMatching, RankedGraspsAreTheTopKPositionsInRankOrder) {
  GraspGroup dump(4);
  std::vector<GraspEvalVerdict> v(4);
  v[0].rank = 2;  // evaluated, beyond K = 2 (a tie kept it): not a position
  v[1].rank = 1;
  v[1].outcome = EvalOutcome::Collision;
  v[2].stage = EvalStage::RemovedByNms;
  v[3].rank = 0;
  v[3].outcome = EvalOutcome::Success;
  v[3].score = 0.4;
  const std::vector<RankedGrasp> r = rankedGrasps(dump, v, 2);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].row, 3u);
  EXPECT_EQ(r[0].state, GraspState::Success);
  EXPECT_DOUBLE_EQ(r[0].mu, 0.4);
  EXPECT_EQ(r[1].row, 1u);
  EXPECT_EQ(r[1].state, GraspState::Collision);
  EXPECT_THROW(rankedGrasps(GraspGroup(3), v, 2), Error);
}

}  // namespace
}  // namespace graspscope
