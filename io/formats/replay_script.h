// graspscope: io/formats/replay_script.h — a replay file for `graspscope view --replay`: scripted
// mouse, key and panel actions, so a test (or a bug report) drives the window exactly as a
// person would, through the same code paths.
//
//   {"version": 1, "actions": [
//     {"set": {"color": "graspness", "nms": true}},      display/grasp settings (view state keys)
//     {"click": [640, 360]},                             left click at a pixel ("shift": true)
//     {"double_click": [640, 360]},                      orbit that point
//     {"move": [100, 200]},                              hover
//     {"drag": {"from": [x, y], "to": [x, y], "button": "left", "steps": 8}},
//     {"scroll": {"at": [x, y], "steps": 1.5}},          positive zooms in
//     {"key": "next_frame"},                             a bound key (see keyNames())
//     {"tool": {"name": "paint", "label": "graspable", "radius": 12}},   or {"tool": "inspect"}
//     {"verdict": {"verdict": "bad", "reason": "empty", "note": "text"}},  the inspected grasp
//     {"choose_view": 17},                               seed inspector: show this view's table
//     {"frame": 3}, {"camera": "realsense"},
//     {"navigation": "arcball"},                         or "turntable"
//     {"ui": false},                                     hide (or show) the panels
//     {"save_view": "out/view.json"}, {"screenshot": "out/window.png"},
//     {"save_layout": "out/ui.json"},                    where the panels and named buttons are
//                                                        (window coordinates), for X-event tests
//     {"export_grasps": true}, {"export_labels": true}, {"undo": true}, {"redo": true},
//     {"wait": 3},                                       frames to let pass
//     {"quit": true}]}
#pragma once

#include <string>
#include <vector>

#include "engine/annotation/annotations.h"
#include "engine/interaction/camera_controller.h"
#include "engine/interaction/input_event.h"
#include "engine/scene/view_state.h"

namespace graspscope::io {

struct ReplayAction {
  enum class Kind {
    Events,
    Set,
    Tool,
    Verdict,
    ChooseView,
    Frame,
    Camera,
    Navigation,
    Ui,
    SaveView,
    Screenshot,
    SaveLayout,
    ExportGrasps,
    ExportLabels,
    Wait,
    Quit
  };
  Kind kind = Kind::Wait;
  std::vector<InputEvent> events;  ///< Events: played one per frame
  DisplayState display;            ///< Set
  bool paint = false;              ///< Tool
  PointLabel label = PointLabel::Graspable;
  float radius = 0;                            ///< Tool: brush radius in pixels (0 = keep)
  GraspVerdict verdict = GraspVerdict::Unset;  ///< Verdict
  BadReason reason = BadReason::None;
  std::string text;  ///< Verdict note, Camera name, SaveView/Screenshot path
  int number = 0;    ///< ChooseView view, Frame id, Wait frames
  NavigationStyle navigation = NavigationStyle::Turntable;
  bool flag = false;  ///< Ui: shown
  std::string where;  ///< "file action N" for errors while playing
};

/// Parses a replay file; throws graspscope::Error naming the file and the action.
std::vector<ReplayAction> readReplayScript(const std::string& path);
std::vector<ReplayAction> parseReplayScript(const std::string& text, const std::string& source);

/// The names "key" actions take, in ViewerKey order from NextFrame.
const std::vector<std::string>& keyNames();

}  // namespace graspscope::io
