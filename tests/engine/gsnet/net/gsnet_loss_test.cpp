// graspscope: tests/engine/gsnet/net/gsnet_loss_test.cpp — GSNet's loss on hand-made tensors.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>

#include "engine/gsnet/net/gsnet_loss.h"

namespace graspscope::gsnet {
namespace {

torch::Tensor t(std::vector<double> v, std::vector<std::int64_t> shape) {
  return torch::tensor(v, torch::kDouble).view(shape);
}

GsnetLossInputs handMade() {
  GsnetLossInputs in;
  // Logits per point (bg, obj): [0,0], [2,0], [0, ln 3]; labels 0, 1, 1.
  in.objectnessScore = t({0.0, 2.0, 0.0, 0.0, 0.0, std::log(3.0)}, {1, 2, 3}).requires_grad_();
  in.objectnessLabel = torch::tensor({0, 1, 1}, torch::kLong).view({1, 3});
  in.graspnessScore = t({0.5, 3.0, 0.26}, {1, 3}).requires_grad_();
  in.graspnessLabel = t({9.0, 0.0, 0.71}, {1, 3, 1});  // point 0 is background: ignored
  in.viewScore = t({0.0, 2.0}, {1, 1, 2}).requires_grad_();
  in.viewLabel = t({0.5, 0.0}, {1, 1, 2});
  in.scorePred = t({0.3, -1.0}, {1, 1, 1, 2}).requires_grad_();
  in.scoreLabel = t({0.8, 0.0}, {1, 1, 1, 2});
  in.widthPred = t({0.9, 5.0}, {1, 1, 1, 2}).requires_grad_();
  in.widthLabel = t({0.05, 0.02}, {1, 1, 1, 2});  // cell 1 has score 0: ignored
  return in;
}

TEST(GsnetLoss, HandMadeTermsAndTotal) {
  const GsnetLosses l = computeGsnetLoss(handMade());
  // CE: −log softmax of the label class.
  const double ce = (std::log(2.0) + std::log(1.0 + std::exp(2.0)) + std::log(4.0 / 3.0)) / 3.0;
  // SmoothL1 β=1: |3 − 0| = 3 → 2.5; |0.26 − 0.71| = 0.45 → 0.5·0.45².
  const double gness = (2.5 + 0.5 * 0.45 * 0.45) / 2.0;
  const double view = (0.5 * 0.25 + 1.5) / 2.0;
  const double score = (0.5 * 0.25 + 0.5) / 2.0;
  const double width = 0.5 * 0.4 * 0.4;  // 0.9 vs 10·0.05
  EXPECT_NEAR(l.objectness.item<double>(), ce, 1e-12);
  EXPECT_NEAR(l.graspness.item<double>(), gness, 1e-12);
  EXPECT_NEAR(l.view.item<double>(), view, 1e-12);
  EXPECT_NEAR(l.score.item<double>(), score, 1e-12);
  EXPECT_NEAR(l.width.item<double>(), width, 1e-12);
  EXPECT_NEAR(l.total.item<double>(), ce + 10 * gness + 100 * view + 15 * score + 10 * width,
              1e-10);
  // Rank error: trunc(20·0.99) = 19 vs 0, trunc(5.2) = 5 vs trunc(14.2) = 14.
  EXPECT_NEAR(l.rankError.item<double>(), (19.0 / 20 + 9.0 / 20) / 2, 1e-12);
  EXPECT_NEAR(l.objectnessAcc.item<double>(), 2.0 / 3.0, 1e-6);
  EXPECT_NEAR(l.objectnessPrec.item<double>(), 1.0, 1e-6);
  EXPECT_NEAR(l.objectnessRecall.item<double>(), 0.5, 1e-6);
}

TEST(GsnetLoss, GradientsReachEveryPrediction) {
  GsnetLossInputs in = handMade();
  computeGsnetLoss(in).total.backward();
  for (const auto* p :
       {&in.objectnessScore, &in.graspnessScore, &in.viewScore, &in.scorePred, &in.widthPred}) {
    ASSERT_TRUE(p->grad().defined());
    EXPECT_TRUE(torch::isfinite(p->grad()).all().item<bool>());
  }
  // Masked-out entries get no gradient: background graspness, zero-score width cell.
  EXPECT_EQ(in.graspnessScore.grad()[0][0].item<double>(), 0.0);
  EXPECT_EQ(in.widthPred.grad()[0][0][0][1].item<double>(), 0.0);
  // d(10·SmoothL1)/dx for the one width cell, |x| < 1: 10·(0.9 − 0.5).
  EXPECT_NEAR(in.widthPred.grad()[0][0][0][0].item<double>(), 10 * 0.4, 1e-12);
}

TEST(GsnetLoss, EmptyMasksGiveZeroNotNaN) {
  GsnetLossInputs in = handMade();
  in.objectnessLabel = torch::zeros({1, 3}, torch::kLong);
  in.scoreLabel = torch::zeros({1, 1, 1, 2}, torch::kDouble);
  const GsnetLosses l = computeGsnetLoss(in);
  EXPECT_EQ(l.graspness.item<double>(), 0.0);
  EXPECT_EQ(l.width.item<double>(), 0.0);
  EXPECT_EQ(l.rankError.item<double>(), 0.0);
  EXPECT_TRUE(std::isfinite(l.total.item<double>()));
}

TEST(GsnetLoss, RejectsMismatchedShapes) {
  GsnetLossInputs in = handMade();
  in.viewLabel = t({0.5, 0.0, 1.0}, {1, 1, 3});
  EXPECT_THROW(computeGsnetLoss(in), std::invalid_argument);
}

}  // namespace
}  // namespace graspscope::gsnet
