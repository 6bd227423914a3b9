// graspscope: tests/engine/gsnet/rank_error_test.cpp — GSNet's rank errors.
#include "engine/gsnet/rank_error.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/error.h"

namespace graspscope::gsnet {
namespace {

TEST(GsnetRankError, BinsClampAndMask) {
  // Bins: 0.05 → 1 vs 0 → 0 (0.05); 0.5 → 10 vs 0.42 → 8 (0.1); 1.2 → clamp 0.99 → 19 vs
  // 0.99 → 19 (0); −0.3 → 0 vs 0 → 0 (0).
  const std::vector<float> pred = {0.05f, 0.5f, 1.2f, -0.3f};
  const std::vector<float> label = {0.0f, 0.42f, 0.99f, 0.0f};
  EXPECT_NEAR(rankError(pred, label), (0.05 + 0.1) / 4, 1e-7);
  const std::vector<std::uint8_t> mask = {1, 1, 0, 1};
  EXPECT_NEAR(rankError(pred, label, mask), (0.05 + 0.1) / 3, 1e-7);
  const std::vector<std::uint8_t> none = {0, 0, 0, 0};
  EXPECT_TRUE(std::isnan(rankError(pred, label, none)));
  EXPECT_THROW(rankError(pred, std::vector<float>(3)), Error);
  EXPECT_THROW(rankError(pred, label, std::vector<std::uint8_t>(2, 1)), Error);
  // Within one bin there is no error at all.
  EXPECT_EQ(rankError(std::vector<float>{0.51f}, std::vector<float>{0.549f}), 0.0f);
}

TEST(GsnetRankError, ViewWise) {
  std::vector<float> pred(2 * 300, 0.0f), label(2 * 300, 0.0f);
  pred[3] = 1.0f;     // 19 vs 0 → 0.95
  label[301] = 0.5f;  // 0 vs 10 → 0.5
  EXPECT_NEAR(viewRankError(pred, label), (0.95 + 0.5) / 600, 1e-8);
  EXPECT_THROW(viewRankError(std::vector<float>(299), std::vector<float>(299)), Error);
}

}  // namespace
}  // namespace graspscope::gsnet
