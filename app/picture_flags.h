// graspscope: app/picture_flags.h — the flags that choose what a picture shows, shared by
// `render` and `view`.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "app/grasp_flags.h"
#include "app/scene_session.h"
#include "engine/scene/picture_settings.h"
#include "engine/scene/view_state.h"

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
  PictureSettings settings(const CLI::App& verb, const std::optional<ViewState>& state) const;
  /// The session these flags and `input` load (the view state's frame unless flags name one).
  SessionOptions session(const InputFlags& input, const CLI::App& verb,
                         const std::optional<ViewState>& state,
                         const PictureSettings& settings) const;
};

}  // namespace graspscope::app
