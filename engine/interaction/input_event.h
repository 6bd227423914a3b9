// graspscope: engine/interaction/input_event.h — mouse and keyboard input as plain data. The
// window turns GLFW callbacks into these, a replay file turns its actions into the same, and
// the viewer's controller reacts to both alike.
#pragma once

#include <Eigen/Core>
#include <string>

namespace graspscope {

enum class MouseButton { Left = 0, Right = 1, Middle = 2 };

/// Keys the viewer binds, independent of GLFW's codes.
enum class ViewerKey {
  None,
  NextFrame,
  PreviousFrame,
  ResetCamera,
  SensorView,
  ToggleUi,
  Undo,
  Redo,
  ToggleBrush,
  ClearSelection,
  BrushGraspable,
  BrushNotGraspable,
  BrushIgnore,
  BrushErase,
  VerdictGood,
  VerdictBad,
  Quit,
  // annotate-scene's window
  Snap,          ///< Space: ICP of the selected object
  DeleteObject,  ///< Delete
  WriteScene,    ///< Ctrl+S
  NextObject,    ///< Tab: select the next posed object
};

struct InputEvent {
  /// Leave: the cursor left the picture (onto a panel, or out of the window), so nothing in
  /// the scene is under it any more.
  enum class Kind { Move, Press, Release, Scroll, Key, Leave };
  Kind kind = Kind::Move;
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();  ///< framebuffer pixels, origin top-left
  MouseButton button = MouseButton::Left;
  bool shift = false, control = false;
  double scrollSteps = 0;  ///< positive: away from the user (zoom in)
  ViewerKey key = ViewerKey::None;
  double time = 0;  ///< seconds, for double-click detection
};

}  // namespace graspscope
