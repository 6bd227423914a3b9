// graspscope: viewer/ui/imgui_frontend.h — the window's Dear ImGui context on GLFW + OpenGL 3.
#pragma once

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

 private:
  ImGuiContext* context_ = nullptr;
};

}  // namespace graspscope::ui
