// graspscope: viewer/ui/ui_helpers.h — small ImGui pieces the panels share.
#pragma once

#include <imgui.h>

#include <string>

#include "engine/annotation/annotations.h"
#include "engine/color/colormap.h"
#include "engine/scene/histogram.h"
#include "engine/scene/viewer_model.h"

namespace graspscope::ui {

inline ImU32 toImColor(const Eigen::Vector3f& c, float alpha = 1.f) {
  const Rgb8 q = toRgb8(c);
  return IM_COL32(q.r, q.g, q.b, static_cast<int>(alpha * 255.f));
}

/// The palette colour painted labels show with (the categorical colormap of the field).
inline Eigen::Vector3f labelColour(PointLabel label) {
  return colormap(ColormapId::Categorical).category(static_cast<int>(label));
}

/// Keeps where the last item (a button) was drawn, under `name`, in model.buttons.
void recordItem(ViewerModel& model, const char* name);

/// A "(?)" that explains the item before it.
void helpMarker(const char* text);

/// The histogram of the coloured field, each bar in its colormap colour, with its range.
void drawHistogram(const Histogram& histogram, const std::string& colormapName);

/// ImGui_ImplOpenGL3_NewFrame (which builds the font atlas texture on the first frame), then
/// the atlas sampled nearest: glyphs sit on whole pixels, and llvmpipe fills the panels faster.
/// `nearestAtlas` remembers the texture already set (0: none; reset it when the atlas is rebuilt,
/// as GL may hand out the old name again).
void newOpenGlFrame(unsigned& nearestAtlas);

/// "0.0123" with 4 significant digits.
std::string formatNumber(double v);

}  // namespace graspscope::ui
