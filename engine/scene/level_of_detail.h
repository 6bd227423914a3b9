// graspscope: engine/scene/level_of_detail.h — how many points the window draws while the
// camera moves: a budget that follows the measured frame time, so a software rasteriser
// (llvmpipe: its cost grows with the number of points, not their size) keeps the frame rate.
#pragma once

#include <cstddef>

namespace graspscope {

/// The limits of the moving-camera point budget.
struct PointBudgetLimits {
  std::size_t min = 4000;           ///< never fewer (a sparse cloud stops reading as a scene)
  std::size_t max = 60000;          ///< never more (the configured budget)
  double targetMs = 1000.0 / 60.0;  ///< the frame time aimed at
};

/// The next frame's budget after a moving frame of a cloud of `points` that was drawn under
/// `budget` in `frameMs` (≤ 0: no measurement, the budget stays). A budget above the cloud
/// counts as the cloud. Shrinks at once when the frame was slow (at most halving), grows
/// slowly when it was clearly fast (at most ×1.25), and leaves a band around the target alone,
/// so it settles instead of oscillating.
std::size_t nextPointBudget(std::size_t budget, std::size_t points, double frameMs,
                            const PointBudgetLimits& limits);

/// Every k-th point drawn for a cloud of `points` under `budget` (1: every point).
std::size_t pointStrideFor(std::size_t points, std::size_t budget);

/// The point size, in pixels, of a moving subset of one point in `thinning` (the stride) whose
/// points are `size` at rest: larger by √thinning, so the subset still covers the surfaces it
/// samples instead of a sprinkle of dots, and at most kMaxMovingGrowth times (fragments cost too).
float movingPointSize(float size, double thinning);

/// The most movingPointSize enlarges a point.
inline constexpr float kMaxMovingGrowth = 3.0f;

}  // namespace graspscope
