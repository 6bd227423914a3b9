// graspscope: engine/scene/histogram.h — the field panel's histogram under the legend.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/color/colormap.h"

namespace graspscope {

/// Counts of a field's values over equal bins of `range` (values outside it are clipped into
/// the end bins and counted in below/above too).
struct Histogram {
  ValueRange range;
  std::vector<std::uint32_t> counts;
  std::uint32_t below = 0, above = 0;
};

/// `bins` equal bins over `range`; non-finite values and hidden points (mask 0) are skipped.
Histogram makeHistogram(const std::vector<float>& values, ValueRange range, int bins = 64,
                        const std::vector<std::uint8_t>* visible = nullptr);

}  // namespace graspscope
