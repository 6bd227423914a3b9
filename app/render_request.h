// graspscope: app/render_request.h — `graspscope render` as a callable: the verb parses its
// flags into RenderOptions and calls renderRequest; the Python module parses the same flags and
// calls it too, with its arrays in memory, so both draw the same picture with the same errors.
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <optional>
#include <string>

#include "app/cli_support.h"
#include "app/landscape_picture.h"
#include "app/picture_flags.h"
#include "engine/camera/view_spec.h"
#include "engine/grasp/grasp.h"
#include "engine/image/image.h"
#include "io/input.h"

namespace graspscope::app {

/// Every flag of `graspscope render`.
struct RenderOptions {
  InputFlags input;
  PictureFlags picture;
  LandscapeFlags landscape;
  std::string view, saveView, output;
  std::string glPlatform = "auto";
  int width = 0, height = 0;
  double azimuth = 25, elevation = 35, zoom = 1;
};

/// What a caller holds in memory instead of files (the Python module's numpy arrays).
struct RenderMemory {
  std::shared_ptr<const io::LoadedInput> input;  ///< replaces loading INPUT
  std::optional<GraspGroup> grasps;              ///< replaces --grasps FILE
};

/// The picture drawn and the camera that drew it.
struct RenderResult {
  ImageRgba8 image;
  ViewSpec view;
};

/// Registers every render flag but -o on `verb` (the verb makes -o required, Python does not).
void addRenderOptions(CLI::App& verb, RenderOptions& o);

/// Loads, composes and renders what `o` says; `verb` tells which flags were given (flags win
/// over a view file's settings). Writes o.output (PNG), o.saveView and the landscape close-up
/// when they are set; an empty o.output only returns the image. Throws graspscope::Error.
RenderResult renderRequest(const RenderOptions& o, const CLI::App& verb,
                           const RenderMemory& memory = {});

}  // namespace graspscope::app
