// graspscope: viewer/render/glfw_context.cpp
#include "viewer/render/glfw_context.h"

#include <GLFW/glfw3.h>

#include <cstdlib>

#include "engine/core/error.h"

namespace graspscope::render {
namespace {
std::string lastGlfwError;
void onGlfwError(int, const char* description) {
  lastGlfwError = description ? description : "?";
}
}  // namespace

bool haveDisplay() {
  const char* x = std::getenv("DISPLAY");
  const char* w = std::getenv("WAYLAND_DISPLAY");
  return (x && *x) || (w && *w);
}

GlfwWindowContext::GlfwWindowContext(int width, int height, const std::string& title,
                                     bool visible) {
  if (!haveDisplay())
    throw Error(
        "no display (DISPLAY and WAYLAND_DISPLAY are unset): the window needs one. Render headless "
        "instead with `graspscope render ... -o OUT.png` (EGL, no X), or run under xvfb-run");
  glfwSetErrorCallback(onGlfwError);
  if (!glfwInit()) throw Error("cannot start GLFW: " + lastGlfwError);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_SAMPLES, 0);  // the picture must equal the headless one: no MSAA
  glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window_) {
    glfwTerminate();
    throw Error("cannot open an OpenGL 3.3 core window: " + lastGlfwError);
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(0);  // never wait for vsync: the viewer only redraws when something changed
}

GlfwWindowContext::~GlfwWindowContext() {
  if (window_) glfwDestroyWindow(window_);
  glfwTerminate();
}

void GlfwWindowContext::makeCurrent() {
  glfwMakeContextCurrent(window_);
}

std::string GlfwWindowContext::description() const {
  return "GLFW window";
}

void GlfwWindowContext::framebufferSize(int& width, int& height) const {
  glfwGetFramebufferSize(window_, &width, &height);
}

}  // namespace graspscope::render
