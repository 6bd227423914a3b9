// graspscope: tests/support/scene_grasps.h — hand-placed grasps on builtin:tabletop.
#pragma once

#include "engine/grasp/grasp.h"

namespace graspscope::test {

/// A top-down grasp (approach −z) at `point`, closing along yaw `yawRad`.
Grasp topDownGrasp(const Eigen::Vector3d& point, double yawRad, double width, double score);

/// Five grasps on the objects of makeTableTopScene(), scores 0.1–0.95.
GraspGroup tableTopGrasps();

}  // namespace graspscope::test
