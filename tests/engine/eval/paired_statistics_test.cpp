// graspscope: tests/engine/eval/paired_statistics_test.cpp — the paired bootstrap and the exact
// sign test on cases worked out by hand.
#include <gtest/gtest.h>

#include "engine/eval/paired_statistics.h"

namespace graspscope {
namespace {

TEST(PairedStatistics, SignTestIsTheExactBinomialTail) {
  // 9 scenes better, 1 worse: p = 2 · P(X ≤ 1), X ~ B(10, 1/2) = 2 · 11 / 1024.
  std::vector<double> d(9, 0.01);
  d.push_back(-0.02);
  const PairedStatistics s = pairedStatistics(d);
  EXPECT_EQ(s.better, 9u);
  EXPECT_EQ(s.worse, 1u);
  EXPECT_NEAR(s.signTestP, 22.0 / 1024.0, 1e-15);
  // Ties are dropped: the same p with two zeros added; and a balanced split gives p = 1.
  d.push_back(0);
  d.push_back(0);
  EXPECT_NEAR(pairedStatistics(d).signTestP, 22.0 / 1024.0, 1e-15);
  EXPECT_EQ(pairedStatistics(d).ties, 2u);
  EXPECT_DOUBLE_EQ(pairedStatistics({0.1, -0.1, 0.2, -0.2}).signTestP, 1.0);
  EXPECT_DOUBLE_EQ(pairedStatistics({0, 0}).signTestP, 1.0);
  // All 12 better: p = 2 / 4096.
  EXPECT_NEAR(pairedStatistics(std::vector<double>(12, 0.5)).signTestP, 2.0 / 4096.0, 1e-16);
  EXPECT_NEAR(binomialHalfCdf(2, 5), (1 + 5 + 10) / 32.0, 1e-15);
}

TEST(PairedStatistics, BootstrapIntervalIsSeededAndHasTheRightSupport) {
  // Equal deltas: every resample has that mean.
  const PairedStatistics flat = pairedStatistics({0.03, 0.03, 0.03});
  EXPECT_DOUBLE_EQ(flat.meanDelta, 0.03);
  EXPECT_NEAR(flat.ci95Low, 0.03, 1e-15);
  EXPECT_NEAR(flat.ci95High, 0.03, 1e-15);
  // {0, 1}: a resample's mean is 0, 1/2 or 1 with probabilities 1/4, 1/2, 1/4, so the 2.5 %
  // and 97.5 % percentiles of 10,000 of them are 0 and 1.
  const PairedStatistics two = pairedStatistics({0, 1});
  EXPECT_DOUBLE_EQ(two.ci95Low, 0);
  EXPECT_DOUBLE_EQ(two.ci95High, 1);
  // The same seed, the same interval; another seed, another one (for a spread sample).
  std::vector<double> d;
  for (int i = 0; i < 30; ++i)
    d.push_back(0.01 * ((i * 37) % 17 - 8));
  const PairedStatistics a = pairedStatistics(d, 10000, 7), b = pairedStatistics(d, 10000, 7),
                         c = pairedStatistics(d, 10000, 8);
  EXPECT_EQ(a.ci95Low, b.ci95Low);
  EXPECT_EQ(a.ci95High, b.ci95High);
  EXPECT_NE(a.ci95Low, c.ci95Low);
  EXPECT_LT(a.ci95Low, a.meanDelta);
  EXPECT_GT(a.ci95High, a.meanDelta);
}

}  // namespace
}  // namespace graspscope
