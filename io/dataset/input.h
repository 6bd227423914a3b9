// graspscope: io/dataset/input.h
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/cloud/point_cloud.h"
#include "engine/frame/rgbd_frame.h"
#include "io/dataset/graspness_files.h"

namespace graspscope::io {

/// The name of the built-in procedural table-top scene as an INPUT.
inline constexpr const char* kBuiltinTableTop = "builtin:tabletop";

/// How an INPUT is loaded.
struct InputOptions {
  std::string labelPath;         ///< Label image for a frame folder (--label).
  bool useWorkspaceMask = true;  ///< Use workspace_mask.png when a frame folder has one.
  bool dropNonFinite = false;    ///< Remove NaN/inf points instead of refusing the file.
  /// Extra per-point fields: (name, .npy path) pairs, one value per point (--field).
  std::vector<std::pair<std::string, std::string>> fields;
  /// For a dataset root (GraspNet layout): which frame (--scene, --frame, --camera).
  int scene = 0, frame = 0;
  std::string camera = "kinect";
  /// Dataset frames: keep GraspNet's masked cloud (depth > 0 and the workspace box) and add the
  /// ground-truth field "graspness" (read from its file, or computed).
  bool groundTruthGraspness = false;
  GraspnessOptions graspness;
};

/// Whatever INPUT was, as a cloud, plus the frame when it was an RGB-D frame (for the sensor
/// view and pixel-aligned data).
struct LoadedInput {
  std::string source;
  PointCloud cloud;
  std::optional<RgbdFrame> frame;
  std::vector<std::int32_t> pixelIndex;  ///< Frames only: the pixel of each point.
  /// Every file the input was read from, so that a verb can refuse to write over one.
  std::vector<std::string> files;
};

/// Loads a frame folder, a dataset root in the GraspNet layout (the frame options.scene,
/// options.frame, options.camera), a .ply/.pcd/.npy cloud file or builtin:tabletop. Throws

/// graspscope::Error naming the file and the problem.
LoadedInput loadInput(const std::string& path, const InputOptions& options);

/// A cloud already in memory (the Python module's arrays) as an INPUT, checked and completed
/// exactly like a cloud file: NaN/inf refused or dropped (options.dropNonFinite), an empty cloud
/// refused, the height field added, options.fields attached. `source` names it in errors.
LoadedInput cloudInput(PointCloud cloud, const std::string& source, const InputOptions& options);

/// Adds a per-point field from an .npy with one value per point ((N,) or (N, 1)).
void attachFieldFromNpy(PointCloud& cloud, const std::string& name, const std::string& path);

}  // namespace graspscope::io
