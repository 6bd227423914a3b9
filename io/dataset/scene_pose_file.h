// graspscope: io/dataset/scene_pose_file.h — the document `annotate-scene` autosaves:
// scenes/scene_NNNN/<camera>/pose_annotation.json, the placed objects and per-frame refinements.
#pragma once

#include <string>
#include <vector>

#include "engine/annotation/scene_poses.h"

namespace graspscope::io {

/// {"version": 1, "objects": [{"model": 3, "to_camera0": [16 numbers, row-major],
///  "refined": {"2": [16 numbers]}}]}
std::string scenePosesToJson(const std::vector<PosedObject>& objects);
/// Parses the document; throws graspscope::Error naming `source` (a pose that is not a rigid
/// transform, a negative model id, a frame that is not a whole number, ...).
std::vector<PosedObject> scenePosesFromJson(const std::string& text, const std::string& source);

/// Reads `path`; an absent file is an empty scene.
std::vector<PosedObject> readScenePoses(const std::string& path);
/// Writes atomically (temporary file, fsync, rename).
void writeScenePoses(const std::string& path, const std::vector<PosedObject>& objects);

}  // namespace graspscope::io
