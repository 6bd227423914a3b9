// graspscope: viewer/window/imgui_frontend.h — the window's Dear ImGui context on GLFW + OpenGL 3.
#pragma once

#include <array>
#include <vector>

#include "engine/scene/viewer_model.h"

struct GLFWwindow;
struct ImGuiContext;

namespace graspscope::ui {

/// Owns the window's ImGui context (separate from the legend painter's) and its GLFW and
/// OpenGL 3 backends. Needs the window's context current for its whole life.
class ImGuiFrontend {
 public:
  /// Installs ImGui's GLFW callbacks, chained after any the window installed before.
  explicit ImGuiFrontend(GLFWwindow* window);
  ~ImGuiFrontend();
  ImGuiFrontend(const ImGuiFrontend&) = delete;
  ImGuiFrontend& operator=(const ImGuiFrontend&) = delete;

  void beginFrame();
  /// Draws the frame's UI into the default framebuffer.
  void endFrame();
  /// The UI wants the mouse or keyboard (a panel is under the cursor, a text field is active).
  bool wantsMouse() const;
  bool wantsKeyboard() const;
  /// A widget is being used (a slider dragged, a text field typed in): it keeps the mouse even
  /// when the cursor leaves its panel.
  bool widgetActive() const;
  /// The panels drawn last frame that take mouse input (popups included, the status toast and
  /// tooltips not), in window coordinates.
  const std::vector<PanelRect>& panels() const { return panels_; }
  bool coversPoint(double x, double y) const;

  /// Scripted input (a replay), fed through the same GLFW callbacks a person's input goes
  /// through (ImGui's, which chain to the window's). ImGui 1.86 polls the cursor and buttons
  /// from GLFW each frame, so while a script runs its pointer replaces GLFW's in beginFrame().
  void scriptCursor(double x, double y);
  void scriptButton(int glfwButton, int action, int mods);
  void scriptScroll(double dy);
  void scriptKey(int glfwKey, int action, int mods);

 private:
  ImGuiContext* context_ = nullptr;
  GLFWwindow* window_ = nullptr;
  std::vector<PanelRect> panels_;
  unsigned nearestAtlas_ = 0;  ///< the font texture set to nearest sampling
  bool scripted_ = false;
  double scriptX_ = 0, scriptY_ = 0;
  std::array<bool, 3> scriptDown_{};
};

}  // namespace graspscope::ui
