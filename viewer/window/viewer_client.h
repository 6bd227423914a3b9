// graspscope: viewer/window/viewer_client.h — what the window loop asks of the application it
// shows. The window owns GL, GLFW and ImGui; the client owns the data and decides everything.
#pragma once

#include <optional>
#include <string>

#include "engine/image/image.h"
#include "engine/interaction/input_event.h"
#include "engine/scene/viewer_model.h"

namespace graspscope {

class PictureRenderer;

class ViewerClient {
 public:
  virtual ~ViewerClient() = default;
  /// The state the panels show and edit.
  virtual ViewerModel& model() = 0;
  /// Mouse and keys the UI did not take.
  virtual void handle(const InputEvent& event) = 0;
  /// The next scripted input event (a replay), at most one per frame. The window feeds it
  /// through its own input path, panels first, exactly as it feeds a person's input, so a
  /// replayed click on a button presses the button.
  virtual std::optional<InputEvent> scriptedInput() { return std::nullopt; }
  /// The framebuffer has a new size (also called once before the first frame).
  virtual void resize(int width, int height) = 0;
  /// Once per frame before drawing: carries out requests and recomposes what changed.
  virtual void update() = 0;
  /// Uploads what changed and draws the picture into the renderer's offscreen target.
  virtual void draw(PictureRenderer& renderer) = 0;
  /// Set when the client wants this frame's window pixels; receives them after the frame.
  virtual std::optional<std::string> screenshotWanted() = 0;
  virtual void screenshotTaken(const std::string& path, const ImageRgba8& pixels) = 0;
  virtual bool wantsQuit() const = 0;
};

}  // namespace graspscope
