// graspscope: app/session/scene_annotation_script.h — what a script (or the window's replay
// file) tells the annotation tool to do, one action at a time.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/session/scene_annotation.h"

namespace graspscope::app {

/// Checks one action (an object with one key) without running it; throws graspscope::Error
/// naming `source` and the action's index. The actions:
///   {"add": {"model": 3, "pixel": [u, v]}}  or  {"add": {"model": 3, "pose": [16 numbers]}}
///   {"select": 0}  {"slide": [dx, dy]} (m, on the table)  {"turn": degrees} (about its normal)
///   {"move": {"rotation_deg": [x, y, z], "shift": [x, y, z]}} (free, in the table frame)
///   {"set_pose": [16 numbers]}  {"snap": true}  {"frame": 2}  {"refine_frame": true}
///   {"remove": true}  {"undo": true}  {"redo": true}
///   {"write_scene": true}  or  {"write_scene": {"collision_labels": false}}
void checkSceneAction(const nlohmann::json& action, const std::string& source, std::size_t index);

/// True when `action` is one of the actions above (an object whose one key names one), so a
/// replay can tell them from the viewer's own actions.
bool isSceneAction(const nlohmann::json& action);

/// Runs one checked action; returns a line saying what it did ("snap: object 2, fitness 0.93,
/// RMSE 1.4 mm, 31 iterations, 42 ms").
std::string runSceneAction(SceneAnnotation& annotation, const nlohmann::json& action);

/// Reads a script file ({"version": 1, "actions": [...]}) and checks every action first, so a
/// typo late in the file stops it before the first action runs.
std::vector<nlohmann::json> readSceneScript(const std::string& path);

}  // namespace graspscope::app
