// graspscope: engine/camera/view_fit.h — framing: a view zoomed and shifted so that given
// content (objects and grippers) fills a chosen part of the picture, nothing cut.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "engine/camera/view_spec.h"
#include "engine/scene/point_style.h"

namespace graspscope {

/// `view` from the same eye and direction, with its focal length and principal point chosen
/// so that every point of `content` in front of the camera projects inside `area` (pixels, y
/// down), shrunk by `margin` × its size on each side, centred there, with square pixels kept.
/// The result always has pinhole intrinsics. A view is returned unchanged when fewer than two
/// points lie in front of it or when they all project to one pixel.
ViewSpec fitViewToContent(const ViewSpec& view, const std::vector<Eigen::Vector3d>& content,
                          const PixelRect& area, double margin = 0.04);

}  // namespace graspscope
