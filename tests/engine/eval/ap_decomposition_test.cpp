// graspscope: tests/engine/eval/ap_decomposition_test.cpp — the AP decomposition on frames worked
// out by hand: the rank weights, each position charged to its cause at each μ, the objects'
// shares, and earned + lost = 1.
#include <gtest/gtest.h>

#include <numeric>

#include "engine/eval/ap_decomposition.h"

namespace graspscope {
namespace {

constexpr std::size_t kCollision = static_cast<std::size_t>(LossCause::Collision);
constexpr std::size_t kEmpty = static_cast<std::size_t>(LossCause::Empty);
constexpr std::size_t kNoContact = static_cast<std::size_t>(LossCause::NoContact);
constexpr std::size_t kNoFc = static_cast<std::size_t>(LossCause::NoForceClosure);
constexpr std::size_t kUnfilled = static_cast<std::size_t>(LossCause::Unfilled);

GraspEvalVerdict ranked(int rank, EvalOutcome outcome, double score, int model) {
  GraspEvalVerdict v;
  v.stage = EvalStage::Evaluated;
  v.outcome = outcome;
  v.score = score;
  v.rank = rank;
  v.modelId = model;
  return v;
}

// precision@k per friction from the definition (reference §4.3 step 10), for K = topK.
void fillAccuracy(FrameEvaluation& e, std::size_t topK) {
  std::vector<const GraspEvalVerdict*> byRank(topK, nullptr);
  for (const auto& v : e.verdicts)
    if (v.rank >= 0) byRank[static_cast<std::size_t>(v.rank)] = &v;
  e.accuracy.assign(topK, {});
  for (std::size_t j = 0; j < 6; ++j) {
    int good = 0;
    for (std::size_t k = 0; k < topK; ++k) {
      if (byRank[k] && succeedsAt(byRank[k]->score, j)) ++good;
      e.accuracy[k][j] = good / double(k + 1);
    }
  }
}

TEST(ApDecomposition, RankWeightsAreTheTailHarmonicSumsOverK) {
  const std::vector<double> w4 = rankWeights(4);
  // w_i = (1/4)(1/i + ... + 1/4), written out.
  EXPECT_DOUBLE_EQ(w4[0], (1 + 1 / 2.0 + 1 / 3.0 + 1 / 4.0) / 4);
  EXPECT_DOUBLE_EQ(w4[1], (1 / 2.0 + 1 / 3.0 + 1 / 4.0) / 4);
  EXPECT_DOUBLE_EQ(w4[2], (1 / 3.0 + 1 / 4.0) / 4);
  EXPECT_DOUBLE_EQ(w4[3], 1 / 16.0);
  const std::vector<double> w50 = rankWeights(50);
  EXPECT_NEAR(std::accumulate(w50.begin(), w50.end(), 0.0), 1.0, 1e-14);
  EXPECT_NEAR(w50[0], 0.0899841, 1e-7);  // H_50 / 50
  EXPECT_DOUBLE_EQ(w50[49], 1 / 2500.0);
}

TEST(ApDecomposition, EachPositionIsChargedToItsCauseAtEachFriction) {
  // K = 4, three ranked grasps: a success that closes at 0.4 (object 7), a collision (7), a
  // success that closes only at 1.0 (9); position 4 is unfilled.
  FrameEvaluation e;
  e.verdicts = {ranked(0, EvalOutcome::Success, 0.4, 7), ranked(1, EvalOutcome::Collision, -1, 7),
                ranked(2, EvalOutcome::Success, 1.0, 9)};
  GraspEvalVerdict removed;  // removed by NMS: no position, no share
  removed.stage = EvalStage::RemovedByNms;
  e.verdicts.push_back(removed);
  fillAccuracy(e, 4);
  const std::vector<double> w = rankWeights(4);
  const FrameApShares s = decomposeFrameAp(e);
  // μ = 0.2: nothing closes; positions 1 and 3 lack force closure at this μ.
  EXPECT_DOUBLE_EQ(s.frame.earned[0], 0);
  EXPECT_DOUBLE_EQ(s.frame.lost[kNoFc][0], w[0] + w[2]);
  EXPECT_DOUBLE_EQ(s.frame.lost[kCollision][0], w[1]);
  EXPECT_DOUBLE_EQ(s.frame.lost[kUnfilled][0], w[3]);
  // μ = 0.4 and 0.8: the first closes, the third does not yet.
  for (std::size_t j : {1u, 3u}) {
    EXPECT_DOUBLE_EQ(s.frame.earned[j], w[0]) << j;
    EXPECT_DOUBLE_EQ(s.frame.lost[kNoFc][j], w[2]) << j;
  }
  // μ = 1.0 and 1.2: both successes earn; earned is graspnetAPI's AP_μ (the accuracy mean):
  // (1 + 1/2 + 2/3 + 2/4) / 4.
  EXPECT_DOUBLE_EQ(s.frame.earned[4], (1 + 0.5 + 2 / 3.0 + 0.5) / 4);
  EXPECT_NEAR(s.frame.earned[4], w[0] + w[2], 1e-15);
  EXPECT_DOUBLE_EQ(s.frame.lost[kNoFc][4], 0);
  for (std::size_t j = 0; j < 6; ++j)
    EXPECT_NEAR(s.frame.total(j), 1.0, 1e-12) << j;
  // The objects: 7 earned position 1 from μ = 0.4 and lost position 2 to collision; 9 earns
  // position 3 from μ = 1.0. Their shares and the unfilled loss make the frame's.
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_DOUBLE_EQ(s.objects.at(7).earned[1], w[0]);
  EXPECT_DOUBLE_EQ(s.objects.at(7).lost[kCollision][5], w[1]);
  EXPECT_DOUBLE_EQ(s.objects.at(9).earned[5], w[2]);
  EXPECT_DOUBLE_EQ(s.objects.at(9).lost[kNoFc][2], w[2]);
  for (std::size_t j = 0; j < 6; ++j) {
    const double objects = s.objects.at(7).total(j) + s.objects.at(9).total(j);
    EXPECT_NEAR(objects + s.frame.lost[kUnfilled][j], 1.0, 1e-15) << j;
  }
}

TEST(ApDecomposition, WorstLostPositionsComeLargestLossFirst) {
  // The K = 4 frame above: rank 1 (collision) loses w2 at every μ, rank 2 (closes at 1.0) loses
  // w3 at four of six, rank 0 (closes at 0.4) loses w1 at one of six.
  std::vector<GraspEvalVerdict> v = {ranked(0, EvalOutcome::Success, 0.4, 7),
                                     ranked(1, EvalOutcome::Collision, -1, 7),
                                     ranked(2, EvalOutcome::Success, 1.0, 9)};
  const std::vector<double> w = rankWeights(4);
  const std::vector<LostPosition> worst = worstLostPositions(v, 4, 5);
  ASSERT_EQ(worst.size(), 3u);
  EXPECT_EQ(worst[0].row, 1u);
  EXPECT_EQ(worst[0].cause, LossCause::Collision);
  EXPECT_DOUBLE_EQ(worst[0].lost, w[1]);
  EXPECT_EQ(worst[1].row, 2u);
  EXPECT_DOUBLE_EQ(worst[1].lost, w[2] * 4 / 6);
  EXPECT_DOUBLE_EQ(worst[1].closesAt, 1.0);
  EXPECT_EQ(worst[2].row, 0u);
  EXPECT_DOUBLE_EQ(worst[2].lost, w[0] / 6);
  EXPECT_EQ(worstLostPositions(v, 4, 1).size(), 1u);
}

TEST(ApDecomposition, EmptyAndContactlessGraspsAndAnEmptyFrame) {
  FrameEvaluation e;
  e.verdicts = {ranked(0, EvalOutcome::Empty, -1, 1), ranked(1, EvalOutcome::NoContact, -1, 1),
                ranked(2, EvalOutcome::NoForceClosure, -1, 2)};
  fillAccuracy(e, 3);
  const std::vector<double> w = rankWeights(3);
  const FrameApShares s = decomposeFrameAp(e);
  for (std::size_t j = 0; j < 6; ++j) {
    EXPECT_DOUBLE_EQ(s.frame.earned[j], 0);
    EXPECT_DOUBLE_EQ(s.frame.lost[kEmpty][j], w[0]);
    EXPECT_DOUBLE_EQ(s.frame.lost[kNoContact][j], w[1]);
    EXPECT_DOUBLE_EQ(s.frame.lost[kNoFc][j], w[2]);
  }
  // No grasp at all: every position unfilled, AP 0.
  FrameEvaluation none;
  fillAccuracy(none, 50);
  const FrameApShares n = decomposeFrameAp(none);
  EXPECT_TRUE(n.objects.empty());
  for (std::size_t j = 0; j < 6; ++j) {
    EXPECT_DOUBLE_EQ(n.frame.earned[j], 0);
    EXPECT_NEAR(n.frame.lost[kUnfilled][j], 1.0, 1e-14);
  }
}

}  // namespace
}  // namespace graspscope
