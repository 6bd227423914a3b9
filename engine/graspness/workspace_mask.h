// graspscope: engine/graspness/workspace_mask.h — GraspNet's training/test outlier mask
// (reference §1.8, workspace mask item 2).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "engine/frame/rgbd_frame.h"

namespace graspscope {

/// graspness_implementation's get_workspace_mask(cloud, seg, trans, organized=True, outlier):
/// every pixel's back-projected point (depth 0 gives the camera centre) is moved into the
/// table frame with `cameraToTable`; the axis-aligned box of the foreground pixels (label > 0)
/// is grown by `outlier` on every side; a pixel is kept when its point is strictly inside.
/// Like the reference, foreground pixels without depth count with the camera centre (they
/// widen the box). Combine with depth > 0 as the reference does (see graspnetFrameMask).
/// Throws graspscope::Error when the frame has no label image or no foreground.
std::vector<std::uint8_t> workspaceMask(const RgbdFrame& frame,
                                        const Eigen::Matrix4d& cameraToTable, double outlier);

/// The mask GraspNet's graspness script and GSNet use: depth > 0 and the workspace mask with
/// outlier 0.02, row-major.
std::vector<std::uint8_t> graspnetFrameMask(const RgbdFrame& frame,
                                            const Eigen::Matrix4d& cameraToTable,
                                            double outlier = 0.02);

}  // namespace graspscope
