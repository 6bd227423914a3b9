// graspscope: app/session/render_request.h — `graspscope render` as a typed request: the verb
// fills a RenderRequest from its flags (app/cli/render_flags.h) and calls renderRequest; the
// Python module fills one too, with its arrays in memory, so both draw the same picture with the
// same errors.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "app/session/landscape_picture.h"
#include "app/session/picture_flags.h"
#include "app/session/request_parsing.h"
#include "engine/camera/view_spec.h"
#include "engine/grasp/grasp.h"
#include "engine/image/image.h"
#include "io/dataset/input.h"

namespace graspscope::app {

/// Every flag of `graspscope render` (a Python render() keyword each).
struct RenderRequest {
  InputFlags input;
  PictureFlags picture;
  LandscapeFlags landscape;
  std::string view, saveView, output;
  std::string glPlatform = "auto";
  int width = 0, height = 0;
  double azimuth = 25, elevation = 35, zoom = 1;
  GivenFlags given;                   ///< the fields the caller set (they win over a view file)
  Spelling spelling = Spelling::Cli;  ///< how errors name the fields
};

/// What a caller holds in memory instead of files (the Python module's numpy arrays).
struct RenderMemory {
  std::shared_ptr<const io::LoadedInput> input;        ///< replaces loading INPUT
  std::optional<GraspGroup> grasps;                    ///< replaces --grasps FILE
  std::optional<ViewState> view;                       ///< replaces --view FILE.json
  std::shared_ptr<const io::PredictionBundle> bundle;  ///< replaces --bundle B.npz
};

/// The picture drawn and the camera that drew it.
struct RenderResult {
  ImageRgba8 image;
  ViewSpec view;
};

/// Loads, composes and renders what `o` says. Writes o.output (PNG), o.saveView and the landscape
/// close-up when they are set; an empty o.output only returns the image. Throws graspscope::Error.
RenderResult renderRequest(const RenderRequest& o, const RenderMemory& memory = {});

}  // namespace graspscope::app
