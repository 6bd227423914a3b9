// graspscope: engine/scene/grasp_style.cpp
#include "engine/scene/grasp_style.h"

#include <algorithm>
#include <cmath>

namespace graspscope {

ResolvedGraspStyle resolveGraspStyle(const GraspGroup& shown, const std::vector<bool>& flagged,
                                     const GraspStyle& style, const std::vector<float>* values) {
  ResolvedGraspStyle r;
  r.style = style;
  std::vector<float> scores;
  if (values) {
    scores = *values;
  } else {
    for (const auto& g : shown)
      scores.push_back(static_cast<float>(g.score));
  }
  const bool categorical = colormap(style.colormap).categorical();
  r.range = style.range       ? *style.range
            : style.autoRange ? finiteRange(scores)
                              : ValueRange{0.f, 1.f};
  if (style.legend && !shown.empty()) {
    LegendSpec legend;
    legend.title = style.title;
    legend.colormap = style.colormap;
    legend.range = r.range;
    if (categorical) {
      for (std::size_t i = 0; i < scores.size(); ++i) {
        if (i < flagged.size() && flagged[i]) continue;
        const int id = static_cast<int>(std::lround(scores[i]));
        if (std::find(legend.categories.begin(), legend.categories.end(), id) ==
            legend.categories.end())
          legend.categories.push_back(id);
      }
      std::sort(legend.categories.begin(), legend.categories.end());
      for (int id : legend.categories)
        legend.categoryNames.push_back(id >= 0 && static_cast<std::size_t>(id) <
                                                      style.categoryNames.size()
                                           ? style.categoryNames[static_cast<std::size_t>(id)]
                                           : std::to_string(id));
    } else {
      for (float s : scores) {
        legend.clippedLow |= s < r.range.min;
        legend.clippedHigh |= s > r.range.max;
      }
    }
    if (std::find(flagged.begin(), flagged.end(), true) != flagged.end())
      legend.swatches.push_back({style.flaggedLabel, style.flaggedColor});
    r.legend = legend;
  }
  return r;
}

}  // namespace graspscope
