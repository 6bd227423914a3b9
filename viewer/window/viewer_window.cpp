// graspscope: viewer/window/viewer_window.cpp
#include "viewer/window/viewer_window.h"

#include <GLFW/glfw3.h>

#include <chrono>
#include <memory>
#include <optional>
#include <utility>

#include "viewer/picture_renderer.h"
#include "viewer/render/backend.h"
#include "viewer/render/glfw_context.h"
#include "viewer/ui/viewer_panels.h"
#include "viewer/window/imgui_frontend.h"

namespace graspscope {
namespace {

struct WindowState {
  ViewerClient* client = nullptr;
  ui::ImGuiFrontend* ui = nullptr;
  unsigned buttonsDown = 0;  // presses that reached the client: their moves and releases do too
  bool overPanel = false;    // the cursor is on a panel (the client was told it left)
  double cursorX = 0, cursorY = 0;
  std::optional<double> scriptTime;  // a scripted event's own clock (double clicks replay)
};

WindowState& stateOf(GLFWwindow* w) {
  return *static_cast<WindowState*>(glfwGetWindowUserPointer(w));
}

// The panels take the mouse where they are drawn, and while one of their widgets is in use
// (a slider dragged past the panel's edge). Decided from the panels of the last frame, for a
// person's input and a replay's alike.
bool uiTakesMouse(const WindowState& s) {
  if (!s.client->model().showUi || !s.ui) return false;
  return s.ui->coversPoint(s.cursorX, s.cursorY) || (s.ui->wantsMouse() && s.ui->widgetActive());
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
  e.time = s.scriptTime.value_or(glfwGetTime());
  return e;
}

void onCursor(GLFWwindow* w, double x, double y) {
  WindowState& s = stateOf(w);
  s.cursorX = x;
  s.cursorY = y;
  if (s.buttonsDown == 0 && uiTakesMouse(s)) {
    // Nothing of the scene is under a panel: the hover must not report the point behind it.
    if (!s.overPanel) s.client->handle(mouseEvent(w, InputEvent::Kind::Leave, 0));
    s.overPanel = true;
    return;
  }
  s.overPanel = false;
  s.client->handle(mouseEvent(w, InputEvent::Kind::Move, 0));
}

void onCursorEnter(GLFWwindow* w, int entered) {
  WindowState& s = stateOf(w);
  if (!entered && s.buttonsDown == 0) s.client->handle(mouseEvent(w, InputEvent::Kind::Leave, 0));
}

void onButton(GLFWwindow* w, int button, int action, int mods) {
  WindowState& s = stateOf(w);
  if (button > GLFW_MOUSE_BUTTON_MIDDLE) return;
  const unsigned bit = 1u << button;
  if (action == GLFW_PRESS) {
    if (uiTakesMouse(s)) return;
    s.buttonsDown |= bit;
  } else {
    if (!(s.buttonsDown & bit)) return;  // its press went to a panel
    s.buttonsDown &= ~bit;
  }
  InputEvent e = mouseEvent(
      w, action == GLFW_PRESS ? InputEvent::Kind::Press : InputEvent::Kind::Release, mods);
  e.button = button == GLFW_MOUSE_BUTTON_LEFT    ? MouseButton::Left
             : button == GLFW_MOUSE_BUTTON_RIGHT ? MouseButton::Right
                                                 : MouseButton::Middle;
  s.client->handle(e);
}

void onScroll(GLFWwindow* w, double, double dy) {
  WindowState& s = stateOf(w);
  if (uiTakesMouse(s)) return;
  InputEvent e = mouseEvent(w, InputEvent::Kind::Scroll, 0);
  e.scrollSteps = dy;
  s.client->handle(e);
}

ViewerKey keyFor(int key, int mods) {
  const bool ctrl = mods & GLFW_MOD_CONTROL, shift = mods & GLFW_MOD_SHIFT;
  if (ctrl && key == GLFW_KEY_Z) return shift ? ViewerKey::Redo : ViewerKey::Undo;
  if (ctrl && key == GLFW_KEY_Y) return ViewerKey::Redo;
  if (ctrl && key == GLFW_KEY_Q) return ViewerKey::Quit;
  if (ctrl && key == GLFW_KEY_S) return ViewerKey::WriteScene;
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
    case GLFW_KEY_SPACE:
      return ViewerKey::Snap;
    case GLFW_KEY_DELETE:
      return ViewerKey::DeleteObject;
    case GLFW_KEY_TAB:
      return ViewerKey::NextObject;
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

// The GLFW key (and modifiers) that keyFor() turns into `key`.
std::pair<int, int> glfwKeyOf(ViewerKey key) {
  for (int k = GLFW_KEY_SPACE; k <= GLFW_KEY_LAST; ++k)
    for (int mods : {0, GLFW_MOD_CONTROL, GLFW_MOD_CONTROL | GLFW_MOD_SHIFT})
      if (keyFor(k, mods) == key) return {k, mods};
  return {GLFW_KEY_UNKNOWN, 0};
}

// A replay's event, through the same callbacks GLFW calls for a person (ImGui's first, which
// chain to the window's), so panels take what they would take from a person.
void injectScripted(GLFWwindow* w, const InputEvent& e) {
  WindowState& s = stateOf(w);
  int ww = 1, wh = 1, fw = 1, fh = 1;
  glfwGetWindowSize(w, &ww, &wh);
  glfwGetFramebufferSize(w, &fw, &fh);
  const double x = e.pixel.x() * ww / std::max(fw, 1), y = e.pixel.y() * wh / std::max(fh, 1);
  const int mods = (e.shift ? GLFW_MOD_SHIFT : 0) | (e.control ? GLFW_MOD_CONTROL : 0);
  const int button = static_cast<int>(e.button);
  s.scriptTime = e.time;
  using K = InputEvent::Kind;
  switch (e.kind) {
    case K::Move:
      s.ui->scriptCursor(x, y);
      onCursor(w, x, y);
      break;
    case K::Press:
    case K::Release:
      s.ui->scriptCursor(x, y);
      s.cursorX = x;
      s.cursorY = y;
      s.ui->scriptButton(button, e.kind == K::Press ? GLFW_PRESS : GLFW_RELEASE, mods);
      break;
    case K::Scroll:
      s.ui->scriptCursor(x, y);
      s.cursorX = x;
      s.cursorY = y;
      s.ui->scriptScroll(e.scrollSteps);
      break;
    case K::Key: {
      const auto [key, keyMods] = glfwKeyOf(e.key);
      s.ui->scriptKey(key, GLFW_PRESS, keyMods);
      s.ui->scriptKey(key, GLFW_RELEASE, keyMods);
      break;
    }
    case K::Leave:
      onCursorEnter(w, GLFW_FALSE);
      break;
  }
  s.scriptTime.reset();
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
  glfwSetCursorEnterCallback(window, onCursorEnter);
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
    if (const auto scripted = client.scriptedInput()) injectScripted(window, *scripted);
    int fw = 0, fh = 0, ww = 1, wh = 1;
    glfwGetFramebufferSize(window, &fw, &fh);
    glfwGetWindowSize(window, &ww, &wh);
    if (fw <= 0 || fh <= 0) continue;  // minimised
    FrameStages stage;
    auto lap = [&, t = t0](double& into) mutable {
      if (!options.stageTimes) return;
      renderer.backend().finish();
      const auto now = Clock::now();
      into = std::chrono::duration<double, std::milli>(now - t).count();
      t = now;
    };
    client.resize(fw, fh);
    client.update();
    renderer.context().makeCurrent();
    lap(stage.update);
    client.draw(renderer);
    lap(stage.scene);
    if (!client.model().showUi) client.model().legendArea.reset();
    if (client.model().showUi) {
      frontend.beginFrame();
      ui::drawViewerPanels(client.model());
      frontend.endFrame();
    }
    lap(stage.panels);
    // Where the panels are, in framebuffer pixels: the picture keeps its legends clear of them.
    std::vector<PanelRect>& panels = client.model().panels;
    panels.clear();
    if (client.model().showUi) {
      const double sx = double(fw) / std::max(1, ww), sy = double(fh) / std::max(1, wh);
      for (const PanelRect& r : frontend.panels())
        panels.push_back({float(r.x * sx), float(r.y * sy), float(r.width * sx),
                          float(r.height * sy), r.name, r.scrolls});
    }
    if (const auto shot = client.screenshotWanted())
      client.screenshotTaken(*shot, renderer.readPixels());
    glfwSwapBuffers(window);
    if (options.stageTimes) {
      lap(stage.swap);
      stats.stages.push_back(stage);
    }
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    stats.frameMs.push_back(ms);
    client.model().frameMs = static_cast<float>(ms);
  }
  return stats;
}

}  // namespace graspscope
