// graspscope: engine/scene/grasp_style.cpp
#include "engine/scene/grasp_style.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>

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
  r.range = style.range ? *style.range : ValueRange{0.f, 1.f};
  std::string title = style.title;
  if (!style.range && style.autoRange && !categorical && !scores.empty()) {
    // The range present: top-50 ground truth spans 0.7–1.0 and would be all red on 0–1.
    const ValueRange present = finiteRange(scores);
    char text[64];
    if (present.max - present.min > 1e-6f) {
      r.range = present;
      std::snprintf(text, sizeof text, " (shown range %.2f-%.2f)", present.min, present.max);
    } else {  // one score: nothing to spread, keep 0–1 so its colour still means its value,
      // widened to take in a score outside it (the bar must contain what it describes)
      r.range = {std::min(0.f, present.min), std::max(1.f, present.max)};
      std::snprintf(text, sizeof text, " (all %.2f)", present.min);
    }
    title += text;
  }
  if (style.legend && !shown.empty()) {
    LegendSpec legend;
    legend.title = title;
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

double gripperPixelsFor(int width, int height) {
  return std::max(3.0, std::min(width, height) / 180.0);
}

DrawingGripper pictureGripper(const DrawingGripper& gripper, const GraspGroup& shown,
                              const ViewSpec& view, double minPixels) {
  if (shown.empty() || gripper.fingerWidth <= 0) return gripper;
  const Eigen::Matrix4d toCamera = worldToCamera(view);
  const PinholeIntrinsics k = effectiveIntrinsics(view);
  std::vector<double> pixels;
  for (const Grasp& g : shown) {
    const double z = (toCamera * g.translation.homogeneous()).z();
    if (z > view.zNear) pixels.push_back(std::min(k.fx, k.fy) * gripper.fingerWidth / z);
  }
  if (pixels.empty()) return gripper;
  std::nth_element(pixels.begin(), pixels.begin() + pixels.size() / 2, pixels.end());
  const double factor = std::max(1.0, minPixels / pixels[pixels.size() / 2]);
  DrawingGripper thick = gripper;
  thick.fingerWidth *= factor;
  thick.height *= factor;
  return thick;
}

}  // namespace graspscope
