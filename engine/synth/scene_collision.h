// graspscope: engine/synth/scene_collision.h — GraspNet's per-scene collision labels: does a
// labelled grasp, placed in the scene, hit the scene?
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "engine/geometry/voxel_grid.h"
#include "engine/grasp/gripper.h"
#include "engine/synth/grasp_labeler.h"

namespace graspscope {

/// Scene collision of labelled grasps with the evaluation gripper. A grasp collides when the
/// gripper touches the other objects, the table (table frame z < 0), or its own object (the
/// object label's `collision`, carried over): graspnetAPI's loaders use this mask alone and
/// ignore the object's own collision array, so the scene mask must include it.
class SceneCollisionLabeler {
 public:
  /// `objectPoints[i]`: surface samples of object i, already posed in the table frame.
  SceneCollisionLabeler(const std::vector<std::vector<Eigen::Vector3f>>& objectPoints,
                        const EvalGripper& gripper, double maxWidth);

  /// The 14,400 flags of one label point of object `objectIndex` (pose: object → table).
  /// `offsets` and `selfCollision` are that point's labels (widths come from the offsets).
  void label(int objectIndex, const Eigen::Matrix4d& objectToTable, const Eigen::Vector3f& point,
             const float* offsets, const std::uint8_t* selfCollision, std::uint8_t* out) const;

 private:
  EvalGripper g_;
  double maxWidth_;
  std::vector<int> owners_;
  PointHashGrid grid_;
  std::vector<Eigen::Vector3f> views_;
};

/// Lowest table-frame z of the evaluation gripper's fingers and palm for a grasp at `point`
/// with axes `rotation` (columns: approach, closing, height), `depth` and `width`.
double gripperLowestZ(const EvalGripper& g, const Eigen::Vector3d& point,
                      const Eigen::Matrix3d& rotation, double depth, double width);

}  // namespace graspscope
