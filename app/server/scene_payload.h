// graspscope: app/server/scene_payload.h — what the browser of `graspscope serve` receives: the
// cloud and fields as compact binary buffers (sent once per frame and field), the picture as
// JSON (the renderer's own style values, gripper buffers and legend images), the inspectors.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/controller/viewer_controller.h"
#include "engine/cloud/point_cloud.h"
#include "engine/image/image.h"

namespace graspscope::app {

/// "GSC1", u32 count, u32 flags (1: colours follow), f32 origin[3], f32 step[3], then u16
/// x, y, z per point (65535 on every axis: a non-finite point) and, with colours, 3 bytes each.
/// Positions are quantised to 1/65534 of the cloud's extent (15 µm over a metre).
std::string encodeCloud(const PointCloud& cloud);
/// "GSF1", u32 count, then the values as f32 (NaN kept: the shader colours it grey).
std::string encodeField(const ScalarField& field);

/// The legends cut out of a legends-only picture, each a PNG data URL with its rectangle.
nlohmann::json legendsJson(const ImageRgba8& legends, const std::vector<PixelRect>& rects);

/// The picture the controller composed, as the browser draws it: the view, the point style
/// (the shader's uniforms: mode, colormap table, range, size, ...), the grippers' template and
/// instance buffers with their style, the visibility key, the model the panels show and the
/// display settings to send back with the next request (flat keys, as a replay's "set").
nlohmann::json pictureJson(ViewerController& controller, const std::string& visibilityKey);
/// The display settings table (displaySettings(): key, section, type, help), the colormap
/// names and the point labels: what the page builds its controls from.
nlohmann::json settingsJson();
/// The inspectors: a seed's landscapes and its angle × depth tables, a grasp's verdict rows.
nlohmann::json inspectionJson(const ViewerModel& model);
/// The view state JSON the window's "save view" writes (viewStateToJson), as an object.
nlohmann::json viewStateObject(const ViewState& state);
/// The display, grasp and selection sections of a view state, merged into one flat object.
nlohmann::json flatDisplay(const ViewState& state);

}  // namespace graspscope::app
