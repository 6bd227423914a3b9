// graspscope: engine/scene/grasp_style.cpp
#include "engine/scene/grasp_style.h"

#include <algorithm>

namespace graspscope {

ResolvedGraspStyle resolveGraspStyle(const GraspGroup& shown, const std::vector<bool>& flagged,
                                     const GraspStyle& style) {
  ResolvedGraspStyle r;
  r.style = style;
  std::vector<float> scores;
  for (const auto& g : shown)
    scores.push_back(static_cast<float>(g.score));
  r.range = style.range       ? *style.range
            : style.autoRange ? finiteRange(scores)
                              : ValueRange{0.f, 1.f};
  if (style.legend && !shown.empty()) {
    LegendSpec legend;
    legend.title = "grasp score";
    legend.colormap = style.colormap;
    legend.range = r.range;

    for (float s : scores) {
      legend.clippedLow |= s < r.range.min;
      legend.clippedHigh |= s > r.range.max;
    }
    if (std::find(flagged.begin(), flagged.end(), true) != flagged.end())
      legend.swatches.push_back({style.flaggedLabel, style.flaggedColor});
    r.legend = legend;
  }
  return r;
}

}  // namespace graspscope
