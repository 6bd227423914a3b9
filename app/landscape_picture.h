// graspscope: app/landscape_picture.h — `render --landscape`: a point's 300-view graspness
// landscape drawn as discs on a sphere around it, the best view as an approach arrow.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "app/cli_support.h"
#include "engine/camera/view_spec.h"
#include "engine/scene/overlay_style.h"
#include "io/input.h"
#include "io/view_landscape.h"

namespace graspscope {
class HeadlessRenderer;
}

namespace graspscope::app {

struct LandscapeFlags {
  std::string at;       ///< POINT_INDEX or x,y,z (camera frame)
  std::string json;     ///< also write the landscape as JSON
  std::string closeup;  ///< close-up picture path (default: OUT with _closeup)
  float radius = 0.03f;
  void add(CLI::App& verb);
  bool enabled() const { return !at.empty(); }
};

/// Everything drawn for one landscape.
struct LandscapeOverlay {
  io::ViewLandscape landscape;
  Eigen::Vector3f center = Eigen::Vector3f::Zero();
  float radius = 0.03f;
  OverlayPoints discs;
  Mesh arrow;
  ResolvedOverlayStyle style;
};

/// Computes the landscape at flags.at for a dataset frame input; throws graspscope::Error for
/// other inputs or a bad point.
LandscapeOverlay buildLandscape(const LandscapeFlags& flags, const io::LoadedInput& in,
                                const InputFlags& input);

/// Disc size (pixels) that makes neighbouring views touch at this view's distance.
float discSize(const LandscapeOverlay& overlay, const ViewSpec& view);

/// The close-up: the sphere alone, seen from the side of `mainView`.
ViewSpec closeupView(const LandscapeOverlay& overlay, const ViewSpec& mainView,
                     const CloudFrame& frame);

}  // namespace graspscope::app
