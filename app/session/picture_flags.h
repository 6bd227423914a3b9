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

struct PictureFlags {
  std::string color = "auto", colormap = "viridis", range, background;
  float pointSize = 0.f;  ///< 0 = automatic
  bool noLegend = false, hideBackground = false;
  std::string bundle, annotations, model;

  int batch = 0;
  GraspFlags grasps;

  void add(CLI::App& verb);
  /// Flags win over a view state's display settings; the view state wins over defaults.
  PictureSettings settings(const GivenFlags& given, const std::optional<ViewState>& state) const;
  /// The session these flags and `input` load (the view state's frame unless flags name one).
  SessionOptions session(const InputFlags& input, const GivenFlags& given,
                         const std::optional<ViewState>& state,
                         const PictureSettings& settings) const;
};

}  // namespace graspscope::app
