// graspscope: engine/scene/level_of_detail.cpp
#include "engine/scene/level_of_detail.h"

#include <algorithm>
#include <cmath>

namespace graspscope {

std::size_t nextPointBudget(std::size_t budget, std::size_t points, double frameMs,
                            const PointBudgetLimits& limits) {
  if (points > 0) budget = std::min(budget, points);
  const auto clampBudget = [&](double b) {
    return std::clamp(static_cast<std::size_t>(std::llround(b)), limits.min,
                      std::max(limits.min, limits.max));
  };
  if (!(frameMs > 0) || !(limits.targetMs > 0)) return clampBudget(double(budget));
  const double ratio = limits.targetMs / frameMs;
  // Frame times are noisy: within 80-105 % of the target the budget is left alone.
  if (ratio > 1.0 / 1.05 && ratio < 1.25) return clampBudget(double(budget));
  // A frame has a fixed part (panels, clear) besides the points: scaling the budget by the
  // whole ratio would overshoot, so each step moves it part of the way.
  const double factor =
      std::clamp(ratio < 1 ? 0.5 + 0.5 * ratio : 1.0 + 0.25 * (ratio - 1.0), 0.5, 1.25);
  return clampBudget(double(budget) * factor);
}

std::size_t pointStrideFor(std::size_t points, std::size_t budget) {
  if (budget == 0 || points <= budget) return 1;
  return (points + budget - 1) / budget;
}

float movingPointSize(float size, double thinning) {
  if (!(thinning > 1.0)) return size;
  return size * static_cast<float>(std::min<double>(std::sqrt(thinning), kMaxMovingGrowth));
}

}  // namespace graspscope
