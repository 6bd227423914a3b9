// graspscope: io/dataset/dataset_frames.h — frames of a GraspNet-layout dataset.
#pragma once

#include <string>
#include <vector>

#include "engine/frame/rgbd_frame.h"
#include "io/dataset/graspnet_layout.h"

namespace graspscope::io {

/// Loads rgb/, depth/, label/ and meta/ of one frame (reference §1.2) and checks them like any
/// frame folder. With `useWorkspaceMask`, an imported capture's workspace_mask/NNNN.png is
/// loaded as frame.mask where it exists. Throws graspscope::Error naming the missing or bad file.
RgbdFrame loadDatasetFrame(const GraspNetLayout& layout, int scene, const std::string& camera,
                           int frame, bool useWorkspaceMask = false);

/// Writes a GraspNet meta .mat: intrinsic_matrix (3×3 double), factor_depth (1×1 double),
/// cls_indexes (1×K int64, 1-based), poses (3×4×K single, object → camera).
void writeMeta(const std::string& path, const PinholeIntrinsics& intrinsics, double factorDepth,
               const std::vector<int>& clsIndexes,
               const std::vector<Eigen::Matrix<double, 3, 4>>& poses);

}  // namespace graspscope::io
