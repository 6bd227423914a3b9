// graspscope: app/session/picture_flags.h — the flags that choose what a picture shows, shared by
// `render` and `view`.
#pragma once

#include <optional>
#include <string>

#include "app/session/grasp_flags.h"
#include "app/session/scene_session.h"
#include "engine/scene/picture_settings.h"
#include "engine/scene/view_state.h"

namespace CLI {
class App;  // add() is defined in app/cli/
}

namespace graspscope::app {

/// What a picture shows: its inputs beside the cloud, and the display settings the caller chose
/// (CLI flags, Python keywords).
struct PictureFlags {
  DisplayState display;  ///< set through setDisplayText / setDisplayFlag
  std::string bundle, annotations, model;

  int batch = 0;
  GraspFlags grasps;

  void add(CLI::App& verb);
  /// The caller's display settings win over a view state's; the view state wins over defaults.
  PictureSettings settings(const std::optional<ViewState>& state) const;
  /// The session these flags and `input` load (the view state's frame unless flags name one).
  SessionOptions session(const InputFlags& input, const GivenFlags& given,
                         const std::optional<ViewState>& state,
                         const PictureSettings& settings) const;
};

}  // namespace graspscope::app
