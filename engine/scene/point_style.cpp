// graspscope: engine/scene/point_style.cpp
#include "engine/scene/point_style.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "engine/core/error.h"

namespace graspscope {

float autoPointSize(std::size_t n, int width, int height) {
  if (n == 0) return 2.f;
  const double area = static_cast<double>(width) * static_cast<double>(height);
  return static_cast<float>(
      std::clamp(std::ceil(std::sqrt(area / static_cast<double>(n))), 2.0, 6.0));
}

ResolvedPointStyle resolvePointStyle(const PointCloud& cloud, const PictureStyle& picture,
                                     const std::string& source) {
  ResolvedPointStyle out;
  out.style = picture.points;
  const PointStyle& style = picture.points;
  if (style.source == ColorSource::Rgb && !cloud.hasColors()) {
    std::string names;
    for (const auto& n : cloud.fieldNames())
      names += (names.empty() ? "" : ", ") + n;
    throw Error(source, "has no colours to draw with --color rgb; colour by a field instead (" +
                            (names.empty() ? std::string("none available") : names) + ")");
  }
  if (style.source != ColorSource::Field) return out;

  out.field = cloud.field(style.field);
  if (!out.field) {
    std::string names;
    for (const auto& n : cloud.fieldNames())
      names += (names.empty() ? "" : ", ") + n;
    throw Error(source, "has no field '" + style.field + "' (available: rgb" +
                            (names.empty() ? "" : ", " + names) + ")");
  }
  if (out.field->categorical) out.style.colormap = ColormapId::Categorical;
  out.range = style.range ? *style.range : finiteRange(out.field->values);
  if (!style.range && style.centredAtZero && !out.field->categorical) {
    const float reach = std::max(std::fabs(out.range.min), std::fabs(out.range.max));
    const float half = reach > 0.f ? reach : 1.f;  // all zeros: 0 still at the centre
    out.range = {-half, half};
  }
  if (out.range.max < out.range.min) std::swap(out.range.min, out.range.max);

  if (picture.legend) {
    LegendSpec legend;
    legend.title = style.field;
    // Lengths in metres (back-projected depth, height above the table): the ticks alone would
    // not say so.
    if (style.field == "depth" || style.field == "height") legend.unit = "m";
    legend.colormap = out.style.colormap;
    legend.range = out.range;
    legend.muted = style.muted;

    if (out.field->categorical) {
      std::set<int> ids;
      for (float v : out.field->values)
        if (std::isfinite(v)) ids.insert(static_cast<int>(std::lround(v)));
      legend.categories.assign(ids.begin(), ids.end());
    } else {
      for (float v : out.field->values) {
        legend.clippedLow |= v < out.range.min;
        legend.clippedHigh |= v > out.range.max;
      }
    }
    out.legend = legend;
  }
  return out;
}

}  // namespace graspscope
