// graspscope: io/formats/grasp_files.h — GraspGroup .npy files and gripper specs.
#pragma once

#include <string>

#include "engine/grasp/grasp.h"
#include "engine/grasp/gripper.h"

namespace graspscope::io {

/// Reads an N×17 GraspGroup .npy (float32 or float64, as GSNet and graspnetAPI write them).
/// Refuses other shapes (e.g. N×16), NaN/inf and non-rotation matrices, naming the row.
/// An empty (0, 17) array is a valid, empty group.
GraspGroup readGraspGroup(const std::string& path);

/// Writes a GraspGroup as graspnetAPI's save_npy does: an (N, 17) float64 array, atomically.
void writeGraspGroup(const std::string& path, const GraspGroup& grasps);

/// The default gripper dimensions (assets/grippers/graspnet.json, embedded in the binary).
const GripperSpec& defaultGripperSpec();
/// Reads a gripper spec JSON with the layout of assets/grippers/graspnet.json.
GripperSpec readGripperSpec(const std::string& path);
GripperSpec parseGripperSpec(const std::string& text, const std::string& source);

}  // namespace graspscope::io
