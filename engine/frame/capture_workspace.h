// graspscope: engine/frame/capture_workspace.h — the support plane of a user's RGB-D capture,
// the table frame GraspNet's files are relative to (cam0_wrt_table), and a workspace mask.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "engine/frame/rgbd_frame.h"
#include "engine/geometry/plane_fit.h"

namespace graspscope {

/// How the workspace of a capture is found.
struct CaptureWorkspaceOptions {
  float planeDistance = 0.01f;  ///< RANSAC inlier distance of the support plane (m)
  float below = 0.02f;          ///< kept below the plane (depth noise of the table top, m)
  float above = 0.40f;          ///< kept above the plane (the tallest object, m)
  /// The table's extent is the 1st–99th percentile box of the plane's inliers (in the table
  /// frame), so a stray coplanar patch (the floor seen past an edge) does not stretch it.
  float boundsPercentile = 0.01f;
  float boundsMargin = 0.02f;  ///< the box grown on every side, as GraspNet's outlier margin
};

/// What findCaptureWorkspace found.
struct CaptureWorkspace {
  Plane plane;                    ///< in the camera frame, normal towards the camera
  Eigen::Matrix4d cameraToTable;  ///< GraspNet's cam0_wrt_table for this frame
  Eigen::Vector2d boundsMin = Eigen::Vector2d::Zero(), boundsMax = Eigen::Vector2d::Zero();
  std::vector<std::uint8_t> mask;  ///< row-major, 255 inside the workspace
  std::size_t pointsWithDepth = 0, planeInliers = 0, maskPixels = 0;
  double cameraHeight = 0;  ///< distance of the camera from the plane (m)
};

/// The table frame of a capture: z along the support plane's normal (towards the camera), the
/// origin where the camera's optical axis meets the plane (the centroid of the inliers when the
/// axis runs nearly parallel to it), x the camera's x axis laid into the plane. The workspace
/// mask keeps pixels with depth whose point lies within the table's extent, from `below` under
/// the plane to `above` over it (the extent grown by `boundsMargin`): a demo-style
/// workspace_mask (reference §1.8, item 1).
/// Throws graspscope::Error naming frame.source when the frame has no depth or no plane holds
/// a fifth of its points.
CaptureWorkspace findCaptureWorkspace(const RgbdFrame& frame,
                                      const CaptureWorkspaceOptions& options = {});

/// The workspace mask of a frame seen from `cameraToTable` with the table extent of `ws` (a
/// later frame of a sequence: cam0_wrt_table · camera_poses[i]).
std::vector<std::uint8_t> captureWorkspaceMask(const RgbdFrame& frame,
                                               const Eigen::Matrix4d& cameraToTable,
                                               const CaptureWorkspace& ws,
                                               const CaptureWorkspaceOptions& options = {});

}  // namespace graspscope
