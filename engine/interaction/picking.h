// graspscope: engine/interaction/picking.h — CPU picking of points and grasps under the cursor,
// from the same ViewSpec the renderer draws with (no GL read-back).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "engine/camera/view_spec.h"
#include "engine/grasp/grasp.h"
#include "engine/grasp/gripper.h"

namespace graspscope {

/// A half-line in world coordinates; `direction` is unit length.
struct Ray {
  Eigen::Vector3d origin;
  Eigen::Vector3d direction;
};

/// The ray from the eye through continuous pixel (u, v) (pixel centres at integers), for
/// field-of-view and pinhole views alike: every point on it projects back to `pixel` with
/// projectToPixel().
Ray rayThroughPixel(const ViewSpec& view, const Eigen::Vector2d& pixel);

/// A picked point.
struct PointPick {
  std::size_t index = 0;
  double pixelDistance = 0;  ///< from the query pixel to the point's projection
  double depth = 0;          ///< camera-frame z (distance along the viewing axis)
};

/// The point under the cursor: of the points pointsInBrush() finds visible within `radiusPx`
/// of `pixel` (in the depth range, unmasked, not hidden behind nearer points of their own
/// pixel neighbourhood), the one projecting nearest to `pixel`; ties go to the smaller depth,
/// then the smaller index, so the answer does not depend on threading. Throws
/// graspscope::Error when the mask's size is not the number of points.
std::optional<PointPick> pickPoint(const std::vector<Eigen::Vector3f>& points, const ViewSpec& view,
                                   const Eigen::Vector2d& pixel, double radiusPx = 4.0,
                                   const std::vector<std::uint8_t>* visible = nullptr);

/// Relative depth tolerance of pointsInBrush(): 2 % of the depth (2 cm at 1 m).
inline constexpr double kBrushDepthTolerance = 0.02;

/// The points a label brush paints: visible points (see pickPoint) projecting within
/// `radiusPx` of `pixel` that are not hidden behind other points in the brush. Occlusion is
/// decided per pixel, not by one front-most depth for the whole brush, so a slanted surface is
/// painted across the brush: the points are binned by the pixel they fall on, and a point is
/// kept when its depth is at most (1 + depthTolerance) times the smallest depth in its pixel
/// and the 8 around it (the neighbours close the gaps between sparse points, so the table does
/// not show through an object). An infinite tolerance keeps every point in the disc. Indices
/// are returned in increasing order.
std::vector<std::size_t> pointsInBrush(const std::vector<Eigen::Vector3f>& points,
                                       const ViewSpec& view, const Eigen::Vector2d& pixel,
                                       double radiusPx,
                                       const std::vector<std::uint8_t>* visible = nullptr,
                                       double depthTolerance = kBrushDepthTolerance);

/// The grasp whose drawn gripper is under the cursor. The ray through `pixel` is intersected
/// with every gripper's triangles (gripperMesh(): the mesh the renderer draws), counting hits
/// between the near and far planes, and the nearest hit wins. When no gripper is hit, the
/// grasp with a projected gripper vertex or grasp point nearest to `pixel`, within `radiusPx`,
/// is returned, so thin or distant grippers stay pickable. Ties go to the smaller index.
/// `shown`, when given, has one entry per grasp and skips the grasps whose entry is zero (the
/// ones the display selection hid); a size mismatch throws graspscope::Error.
std::optional<std::size_t> pickGrasp(const GraspGroup& grasps, const ViewSpec& view,
                                     const Eigen::Vector2d& pixel, double radiusPx,
                                     const DrawingGripper& gripper,
                                     const std::vector<std::uint8_t>* shown = nullptr);

}  // namespace graspscope
