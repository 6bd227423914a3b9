// graspscope: engine/gsnet/rank_error.cpp
#include "engine/gsnet/rank_error.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "engine/core/error.h"

namespace graspscope::gsnet {
namespace {

// The rank bin of a value: trunc(20·clamp(v, 0, 0.99)) in float32, so 0.05 lands in bin 1 and
// 0.99 in bin 19.
float rankBin(float v) {
  return std::trunc(std::clamp(v, 0.0f, 0.99f) * 20.0f);
}

}  // namespace

float rankError(std::span<const float> pred, std::span<const float> label,
                std::span<const std::uint8_t> mask) {
  if (pred.size() != label.size() || (!mask.empty() && mask.size() != pred.size()))
    throw Error("GSNet rank error: " + std::to_string(pred.size()) + " predictions, " +
                std::to_string(label.size()) + " labels and " + std::to_string(mask.size()) +
                " mask entries");
  // Accumulated in double: torch's float32 mean sums pairwise, which double matches closely.
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < pred.size(); ++i) {
    if (!mask.empty() && !mask[i]) continue;
    sum += std::abs(rankBin(pred[i]) - rankBin(label[i])) / 20.0f;
    ++n;
  }
  if (n == 0) return std::numeric_limits<float>::quiet_NaN();
  return static_cast<float>(sum / static_cast<double>(n));
}

float viewRankError(std::span<const float> viewScores, std::span<const float> viewGraspness,
                    int numViews) {
  if (numViews < 1 || viewScores.size() % static_cast<std::size_t>(numViews) != 0)
    throw Error("GSNet view rank error: " + std::to_string(viewScores.size()) +
                " view scores are not rows of " + std::to_string(numViews));
  return rankError(viewScores, viewGraspness);
}

}  // namespace graspscope::gsnet
