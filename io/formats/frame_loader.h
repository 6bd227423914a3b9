// graspscope: io/formats/frame_loader.h
#pragma once

#include <string>

#include "engine/frame/rgbd_frame.h"

namespace graspscope::io {

/// The files of one RGB-D frame. Empty optional paths are skipped.
struct FrameFiles {
  std::string color;  ///< 8-bit RGB(A) PNG; optional.
  std::string depth;  ///< uint16 PNG (or .npy) in sensor units; required.
  std::string meta;   ///< GraspNet meta .mat; required.
  std::string mask;   ///< Workspace mask PNG (non-zero = keep); optional.
  std::string label;  ///< Label PNG (0 = background, v = model id + 1); optional.
};

/// Loads and validates a frame (reference §1.2): depth must be single-channel 16-bit, the meta
/// must hold intrinsic_matrix, factor_depth > 0, cls_indexes and poses, and every image must
/// have the depth image's size. Throws graspscope::Error naming the offending file.
RgbdFrame loadFrame(const FrameFiles& files);

/// The files of a frame folder laid out like ../shared/data/graspnet-baseline:
/// color.png, depth.png, meta.mat and an optional workspace_mask.png.
FrameFiles frameFolderFiles(const std::string& folder, bool useWorkspaceMask = true);

/// True when `folder` looks like a frame folder (has depth and meta files).
bool isFrameFolder(const std::string& folder);

/// Reads an 8-bit RGB(A) or grey PNG (16-bit keeps its high bytes) into frame.color; throws
/// graspscope::Error naming it when its size is not frame.width × frame.height.
void readColor(const std::string& path, RgbdFrame& frame);

/// Reads a GraspNet meta .mat into `frame` (intrinsics, factor_depth, cls_indexes, poses).
void readMeta(const std::string& path, RgbdFrame& frame);

}  // namespace graspscope::io
