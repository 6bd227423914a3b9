// graspscope: tests/engine/scene/level_of_detail_test.cpp — the moving-camera point budget: it
// settles where a frame with a fixed part and a per-point part meets the target, stays inside
// its limits, and ignores frames it has no measurement of.
#include <gtest/gtest.h>

#include "engine/scene/level_of_detail.h"

namespace graspscope {
namespace {

TEST(PointBudget, SettlesAtTheTargetFrameTime) {
  // llvmpipe-like: 9 ms of panels and clear plus 0.6 µs per point drawn; 20k points = 21 ms.
  const auto frameMs = [](std::size_t drawn) { return 9.0 + 0.0006 * double(drawn); };
  const PointBudgetLimits limits{4000, 60000, 1000.0 / 60.0};
  const std::size_t points = 20000;
  std::size_t budget = limits.max;
  double last = 0;
  for (int frame = 0; frame < 60; ++frame) {
    const std::size_t drawn = points / pointStrideFor(points, budget);
    last = frameMs(drawn);
    budget = nextPointBudget(budget, points, last, limits);
  }
  EXPECT_LE(last, limits.targetMs * 1.05);
  EXPECT_GT(last, limits.targetMs * 0.6) << "the budget fell much further than needed";
  EXPECT_EQ(pointStrideFor(points, budget), 2u);  // 10,000 points: 15 ms
}

TEST(PointBudget, StaysInsideItsLimitsAndKeepsItWithoutAMeasurement) {
  const PointBudgetLimits limits{4000, 60000, 16.0};
  const std::size_t n = 513688;
  EXPECT_EQ(nextPointBudget(60000, n, 0.0, limits), 60000u);  // no frame time yet
  EXPECT_EQ(nextPointBudget(60000, n, -1.0, limits), 60000u);
  EXPECT_EQ(nextPointBudget(60000, n, 16.0, limits), 60000u);  // on target: unchanged
  EXPECT_EQ(nextPointBudget(60000, n, 32.0, limits), 45000u);  // twice too slow: 3/4
  const std::size_t slow = nextPointBudget(60000, n, 1000.0, limits);
  EXPECT_GE(slow, 30000u);  // at most halved per frame
  EXPECT_LT(slow, 31000u);
  EXPECT_EQ(nextPointBudget(5000, n, 1000.0, limits), 4000u);  // never below the minimum
  EXPECT_EQ(nextPointBudget(50000, n, 1.0, limits), 60000u);   // fast: grows, to the maximum
  EXPECT_EQ(nextPointBudget(20000, n, 8.0, limits), 25000u);   // at most ×1.25 per frame
  // A budget above the cloud counts as the cloud: one slow frame already thins a 20k cloud.
  EXPECT_EQ(pointStrideFor(20000, nextPointBudget(60000, 20000, 32.0, limits)), 2u);
}

TEST(PointBudget, StrideDrawsAtMostTheBudget) {
  EXPECT_EQ(pointStrideFor(20000, 60000), 1u);
  EXPECT_EQ(pointStrideFor(20000, 0), 1u);
  EXPECT_EQ(pointStrideFor(513688, 60000), 9u);  // 57,077 points drawn
  EXPECT_EQ(pointStrideFor(20000, 12000), 2u);
}

TEST(PointBudget, MovingPointsGrowWithTheThinningUpToThreeTimes) {
  EXPECT_FLOAT_EQ(movingPointSize(2.0f, 1.0), 2.0f);  // every point: as at rest
  EXPECT_FLOAT_EQ(movingPointSize(2.0f, 0.0), 2.0f);  // no subset known
  EXPECT_FLOAT_EQ(movingPointSize(1.0f, 4.0), 2.0f);  // a quarter of the points, twice as wide
  EXPECT_FLOAT_EQ(movingPointSize(1.0f, 2.25), 1.5f);
  EXPECT_FLOAT_EQ(movingPointSize(1.0f, 13.0), kMaxMovingGrowth);  // 1/13: capped
  EXPECT_FLOAT_EQ(movingPointSize(4.0f, 100.0), 12.0f);
}

}  // namespace
}  // namespace graspscope
