// graspscope: viewer/ui/overlay_painter.h
#pragma once

#include <memory>

#include "engine/scene/point_style.h"

struct ImGuiContext;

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

  /// Draws the legend in the bottom-left corner of a width×height target. Text scales with
  /// the image height (1× up to 900 px, 2× up to 1800 px, ...).
  void drawLegend(const LegendSpec& legend, int width, int height);

 private:
  void beginFrame(int width, int height);
  void endFrame();
  ImGuiContext* context_ = nullptr;
  int fontScale_ = 0;
};

}  // namespace graspscope::ui
