// graspscope: viewer/window/viewer_window.cpp
#include "viewer/window/viewer_window.h"

#include <GLFW/glfw3.h>

#include <chrono>
#include <memory>

#include "viewer/picture_renderer.h"
#include "viewer/render/glfw_context.h"
#include "viewer/ui/imgui_frontend.h"
#include "viewer/ui/viewer_panels.h"

namespace graspscope {
namespace {

struct WindowState {
  ViewerClient* client = nullptr;
  ui::ImGuiFrontend* ui = nullptr;
  bool mouseDown = false;  // a press reached the client: its moves and release do too
  double cursorX = 0, cursorY = 0;
};

WindowState& stateOf(GLFWwindow* w) {
  return *static_cast<WindowState*>(glfwGetWindowUserPointer(w));
}

bool uiWantsMouse(const WindowState& s) {
  return s.client->model().showUi && s.ui && s.ui->wantsMouse();
}

// Window coordinates → framebuffer pixels (they differ on HiDPI screens).
Eigen::Vector2d toPixels(GLFWwindow* w, double x, double y) {
  int ww = 1, wh = 1, fw = 1, fh = 1;
  glfwGetWindowSize(w, &ww, &wh);
  glfwGetFramebufferSize(w, &fw, &fh);
  return {x * fw / std::max(ww, 1), y * fh / std::max(wh, 1)};
}

InputEvent mouseEvent(GLFWwindow* w, InputEvent::Kind kind, int mods) {
  WindowState& s = stateOf(w);
  InputEvent e;
  e.kind = kind;
  e.pixel = toPixels(w, s.cursorX, s.cursorY);
  e.shift = mods & GLFW_MOD_SHIFT;
  e.control = mods & GLFW_MOD_CONTROL;
  e.time = glfwGetTime();
  return e;
}

void onCursor(GLFWwindow* w, double x, double y) {
  WindowState& s = stateOf(w);
  s.cursorX = x;
  s.cursorY = y;
  if (!s.mouseDown && uiWantsMouse(s)) return;
  s.client->handle(mouseEvent(w, InputEvent::Kind::Move, 0));
}

void onButton(GLFWwindow* w, int button, int action, int mods) {
  WindowState& s = stateOf(w);
  if (button > GLFW_MOUSE_BUTTON_MIDDLE) return;
  if (action == GLFW_PRESS) {
    if (uiWantsMouse(s)) return;
    s.mouseDown = true;
  } else if (!s.mouseDown) {
    return;
  }
  InputEvent e = mouseEvent(
      w, action == GLFW_PRESS ? InputEvent::Kind::Press : InputEvent::Kind::Release, mods);
  e.button = button == GLFW_MOUSE_BUTTON_LEFT    ? MouseButton::Left
             : button == GLFW_MOUSE_BUTTON_RIGHT ? MouseButton::Right
                                                 : MouseButton::Middle;
  if (action == GLFW_RELEASE)
    s.mouseDown = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
  s.client->handle(e);
}

void onScroll(GLFWwindow* w, double, double dy) {
  WindowState& s = stateOf(w);
  if (uiWantsMouse(s)) return;
  InputEvent e = mouseEvent(w, InputEvent::Kind::Scroll, 0);
  e.scrollSteps = dy;
  s.client->handle(e);
}

ViewerKey keyFor(int key, int mods) {
  const bool ctrl = mods & GLFW_MOD_CONTROL, shift = mods & GLFW_MOD_SHIFT;
  if (ctrl && key == GLFW_KEY_Z) return shift ? ViewerKey::Redo : ViewerKey::Undo;
  if (ctrl && key == GLFW_KEY_Y) return ViewerKey::Redo;
  if (ctrl && key == GLFW_KEY_Q) return ViewerKey::Quit;
  if (ctrl) return ViewerKey::None;
  switch (key) {
    case GLFW_KEY_N:
    case GLFW_KEY_PAGE_DOWN:
      return ViewerKey::NextFrame;
    case GLFW_KEY_P:
    case GLFW_KEY_PAGE_UP:
      return ViewerKey::PreviousFrame;
    case GLFW_KEY_R:
      return ViewerKey::ResetCamera;
    case GLFW_KEY_S:
      return ViewerKey::SensorView;
    case GLFW_KEY_H:
      return ViewerKey::ToggleUi;
    case GLFW_KEY_B:
      return ViewerKey::ToggleBrush;
    case GLFW_KEY_ESCAPE:
      return ViewerKey::ClearSelection;
    case GLFW_KEY_1:
      return ViewerKey::BrushGraspable;
    case GLFW_KEY_2:
      return ViewerKey::BrushNotGraspable;
    case GLFW_KEY_3:
      return ViewerKey::BrushIgnore;
    case GLFW_KEY_0:
      return ViewerKey::BrushErase;
    case GLFW_KEY_G:
      return ViewerKey::VerdictGood;
    case GLFW_KEY_X:
      return ViewerKey::VerdictBad;
    default:
      return ViewerKey::None;
  }
}

void onKey(GLFWwindow* w, int key, int, int action, int mods) {
  WindowState& s = stateOf(w);
  if (action == GLFW_RELEASE || (s.client->model().showUi && s.ui && s.ui->wantsKeyboard())) return;
  InputEvent e;
  e.kind = InputEvent::Kind::Key;
  e.key = keyFor(key, mods);
  if (e.key != ViewerKey::None) s.client->handle(e);
}

}  // namespace

WindowStats runViewerWindow(ViewerClient& client, const WindowOptions& options) {
  auto context = std::make_unique<render::GlfwWindowContext>(options.width, options.height,
                                                             options.title, options.visible);
  GLFWwindow* window = context->window();
  PictureRenderer renderer(std::move(context));
  renderer.drawToWindow();
  WindowState state;
  state.client = &client;
  glfwSetWindowUserPointer(window, &state);
  glfwSetCursorPosCallback(window, onCursor);
  glfwSetMouseButtonCallback(window, onButton);
  glfwSetScrollCallback(window, onScroll);
  glfwSetKeyCallback(window, onKey);
  ui::ImGuiFrontend frontend(window);  // chains its callbacks before ours
  state.ui = &frontend;

  WindowStats stats;
  stats.glRenderer = renderer.glRenderer();
  using Clock = std::chrono::steady_clock;
  while (!glfwWindowShouldClose(window) && !client.wantsQuit()) {
    if (options.continuous) {
      glfwPollEvents();
    } else {
      glfwWaitEventsTimeout(0.1);  // idle: no redraw storm, but replies to the OS
    }
    const auto t0 = Clock::now();
    int fw = 0, fh = 0;
    glfwGetFramebufferSize(window, &fw, &fh);
    if (fw <= 0 || fh <= 0) continue;  // minimised
    client.resize(fw, fh);
    client.update();
    renderer.context().makeCurrent();
    client.draw(renderer);
    if (client.model().showUi) {
      frontend.beginFrame();
      ui::drawViewerPanels(client.model());
      frontend.endFrame();
    }
    if (const auto shot = client.screenshotWanted())
      client.screenshotTaken(*shot, renderer.readPixels());
    glfwSwapBuffers(window);
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    stats.frameMs.push_back(ms);
    client.model().frameMs = static_cast<float>(ms);
  }
  return stats;
}

}  // namespace graspscope
