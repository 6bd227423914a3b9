// graspscope: engine/grasp/grasp_inspection.h — why a grasp is what it is: the scene points
// between its fingers and inside each gripper part, with the detector's verdict.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "engine/grasp/model_free_collision.h"

namespace graspscope {

/// The grasp inspector's content for one grasp.
struct GraspInspection {
  std::size_t index = 0;  ///< row of the input grasps
  Grasp grasp;
  GraspCollision collision;  ///< the model-free detector's verdict
  std::vector<Eigen::Vector3f> pointsBetweenFingers;
  std::array<std::vector<Eigen::Vector3f>, kGripperPartCount> pointsInParts;
  std::vector<std::pair<std::string, std::string>> verdicts;  ///< (what, verdict) rows
};

/// Runs the detector on one grasp and collects the scene voxels it counted, per part.
GraspInspection inspectGrasp(std::size_t index, const Grasp& grasp,
                             const ModelFreeCollisionDetector& detector,
                             const CollisionOptions& options = {});

}  // namespace graspscope
