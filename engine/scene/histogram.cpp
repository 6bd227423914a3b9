// graspscope: engine/scene/histogram.cpp
#include "engine/scene/histogram.h"

#include <algorithm>
#include <cmath>

namespace graspscope {

Histogram makeHistogram(const std::vector<float>& values, ValueRange range, int bins,
                        const std::vector<std::uint8_t>* visible) {
  Histogram h;
  h.range = range;
  h.counts.assign(static_cast<std::size_t>(std::max(bins, 1)), 0);
  const bool masked = visible && visible->size() == values.size();
  const double span = double(range.max) - double(range.min);
  const int last = static_cast<int>(h.counts.size()) - 1;
  for (std::size_t i = 0; i < values.size(); ++i) {
    const float v = values[i];
    if (!std::isfinite(v) || (masked && !(*visible)[i])) continue;
    int bin = 0;
    if (v < range.min) {
      ++h.below;
    } else if (v > range.max) {
      ++h.above;
      bin = last;
    } else if (span > 0) {
      // The top edge belongs to the last bin, as with numpy.histogram.
      bin = std::min(last, static_cast<int>((double(v) - range.min) / span * (last + 1)));
    }
    ++h.counts[static_cast<std::size_t>(bin)];
  }
  return h;
}

}  // namespace graspscope
