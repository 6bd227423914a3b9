// graspscope: io/formats/view_spec_json.h
#pragma once

#include <string>

#include "engine/camera/view_spec.h"
#include "engine/scene/view_state.h"

namespace graspscope::io {

/// A view spec as JSON text:
/// {"version": 1, "eye": [x,y,z], "target": [x,y,z], "up": [x,y,z], "fov_y_deg": f,
///  "width": W, "height": H, "near": n, "far": f,
///  "intrinsics": {"fx": .., "fy": .., "cx": .., "cy": ..}}   (intrinsics optional)
std::string viewSpecToJson(const ViewSpec& view);
/// Parses JSON text; `source` names it in errors. Missing keys keep ViewSpec's defaults
/// except width and height, which are required.
ViewSpec viewSpecFromJson(const std::string& text, const std::string& source);

ViewSpec readViewSpec(const std::string& path);
void writeViewSpec(const std::string& path, const ViewSpec& view);

/// A view spec with the optional sections the window writes, one key per display setting of
/// displaySettings() (engine/scene/picture_settings.h) in the section its row names:
///   "display": {"color", "colormap", "range": [min, max], "point_size", "legend", ...},
///   "grasps": {"nms", "collision", "show_collided", "top", "per_object", "min_score", ...},
///   "selection": {"landscape_at": [x, y, z], "grasp"},  "frame": {"scene", "frame", "camera"}
/// Plain view specs read as a ViewState with an empty display; an unknown key is refused with
/// the known ones listed.
std::string viewStateToJson(const ViewState& state);
ViewState viewStateFromJson(const std::string& text, const std::string& source);
/// One flat object of display, grasp and selection keys (a replay file's "set" action).
/// Unknown keys are refused, so a typo does not silently do nothing.
DisplayState displayStateFromJson(const std::string& text, const std::string& source);
ViewState readViewState(const std::string& path);

void writeViewState(const std::string& path, const ViewState& state);

}  // namespace graspscope::io
