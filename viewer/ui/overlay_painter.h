// graspscope: viewer/ui/overlay_painter.h
#pragma once

#include <memory>
#include <vector>

#include "engine/scene/point_style.h"

struct ImGuiContext;
struct ImVec2;

namespace graspscope::ui {

/// Draws picture overlays (the colour legend) with Dear ImGui into the framebuffer that is
/// currently bound, after the renderer has drawn the scene: the window and the headless PNG
/// get the same legend pixels. Owns a private ImGui context, so it never disturbs the
/// window's UI context. Needs a current OpenGL 3.3 context for its whole life.
class OverlayPainter {
 public:
  OverlayPainter();
  ~OverlayPainter();
  OverlayPainter(const OverlayPainter&) = delete;
  OverlayPainter& operator=(const OverlayPainter&) = delete;

  /// Where drawLegends would put each legend's panel (pixels, y down), without drawing.
  std::vector<PixelRect> layoutLegends(const std::vector<LegendSpec>& legends, int width,
                                       int height, const LegendLayout& layout);
  /// Draws the legends side by side from the bottom-left corner of a width×height target,
  /// stacked down its right edge, or stacked upwards inside layout.area. Text scales with the
  /// image height (1× up to 900 px, 2× up to 1800 px, ...) unless layout.textScale is set.
  /// Returns the panels' rectangles.
  std::vector<PixelRect> drawLegends(const std::vector<LegendSpec>& legends, int width, int height,
                                     const LegendLayout& layout = {});
  void drawLegend(const LegendSpec& legend, int width, int height) {
    drawLegends({legend}, width, height);
  }

 private:
  void beginFrame(int width, int height, int textScale);
  void endFrame();
  std::vector<PixelRect> place(const std::vector<LegendSpec>& legends, int width, int height,
                               const LegendLayout& layout);
  /// The panel size of one legend (ImGui's font must be current).
  ImVec2 panelSize(const LegendSpec& legend) const;
  /// Draws one legend into its panel rectangle.
  void drawOne(const LegendSpec& legend, const PixelRect& panel);
  ImGuiContext* context_ = nullptr;
  int fontScale_ = 0;
  unsigned nearestAtlas_ = 0;  ///< the font texture set to nearest sampling
  float barWidth_ = 0;         ///< Colour bar length of this frame's legends (pixels).
};

}  // namespace graspscope::ui
