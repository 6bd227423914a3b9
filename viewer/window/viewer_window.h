// graspscope: viewer/window/viewer_window.h — the desktop window: a GLFW context handed to
// the same PictureRenderer the headless path uses, ImGui panels over the picture, and input
// turned into InputEvents for the client.
#pragma once

#include <string>
#include <vector>

#include "viewer/window/viewer_client.h"

namespace graspscope {

struct WindowOptions {
  int width = 1280, height = 720;  ///< framebuffer pixels wanted
  std::string title = "graspscope";
  bool visible = true;
  /// Redraw continuously (replays, benchmarks) instead of waiting for input.
  bool continuous = false;
  /// Waits for the GPU after each stage of a frame and records WindowStats::stages (benchmarks
  /// only: the waits cost the overlap of CPU and GPU work, so frames get slower).
  bool stageTimes = false;
};

/// Milliseconds of one frame's stages (WindowOptions::stageTimes).
struct FrameStages {
  double update = 0, scene = 0, panels = 0, swap = 0;
};

/// Frame times (update + draw + panels + swap) of every frame drawn, in milliseconds.
struct WindowStats {
  std::vector<double> frameMs;
  std::vector<FrameStages> stages;  ///< with WindowOptions::stageTimes
  std::string glRenderer;
};

/// Opens the window and runs until it is closed or the client wants to quit. Throws
/// graspscope::Error when there is no display or no OpenGL 3.3 context.
WindowStats runViewerWindow(ViewerClient& client, const WindowOptions& options);

}  // namespace graspscope
