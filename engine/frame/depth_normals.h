// graspscope: engine/frame/depth_normals.h — a depth image's points with surface normals from
// their pixel neighbours, the target of the annotation tool's ICP snap.
#pragma once

#include "engine/frame/rgbd_frame.h"
#include "engine/geometry/icp_registration.h"

namespace graspscope {

/// Every pixel with depth as a camera-frame point (GraspNet's back-projection), with the unit
/// normal of the plane through its neighbours `step` pixels left, right, up and down, turned
/// towards the camera; zero where a neighbour lacks depth or lies over `maxJump` (m) away in
/// depth (an occluding edge, whose normal would be meaningless). In row-major pixel order.
IcpTarget depthTarget(const RgbdFrame& frame, int step = 2, double maxJump = 0.01);

}  // namespace graspscope
