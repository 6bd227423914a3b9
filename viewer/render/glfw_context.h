// graspscope: viewer/render/glfw_context.h — an OpenGL 3.3 core context with a window.
#pragma once

#include <memory>
#include <string>

#include "viewer/render/gl_context.h"

struct GLFWwindow;

namespace graspscope::render {

/// True when a display server is reachable (DISPLAY or WAYLAND_DISPLAY is set).
bool haveDisplay();

/// A GLFW window with a GL 3.3 core context, current after construction. Throws
/// graspscope::Error when there is no display (pointing at `graspscope render`) or GLFW
/// cannot create the window.
class GlfwWindowContext final : public GlContext {
 public:
  GlfwWindowContext(int width, int height, const std::string& title, bool visible = true);
  ~GlfwWindowContext() override;
  void makeCurrent() override;
  std::string description() const override;
  GLFWwindow* window() const { return window_; }
  /// Framebuffer size in pixels (may differ from the window size on HiDPI screens).
  void framebufferSize(int& width, int& height) const;

 private:
  GLFWwindow* window_ = nullptr;
};

}  // namespace graspscope::render
