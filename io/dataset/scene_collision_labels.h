// graspscope: io/dataset/scene_collision_labels.h — collision_label/scene_NNNN/
// collision_labels.npz for posed objects (graspnetAPI's layout, reference §1.6), shared by
// `synth` and `annotate-scene`'s "write scene".
#pragma once

#include <Eigen/Core>
#include <vector>

#include "engine/grasp/gripper.h"
#include "io/dataset/graspnet_layout.h"

namespace graspscope::io {

/// One object of the scene, in object_id_list order.
struct CollisionSceneObject {
  int modelId = 0;
  Eigen::Matrix4d objectToTable = Eigen::Matrix4d::Identity();
  std::vector<Eigen::Vector3f> collisionPoints;  ///< its surface samples, posed in the table frame
};

/// Writes the scene's mask: for each object's label points (grasp_label/NNN_labels.npz) every
/// grasp that touches another object, the table or its own object, with a progress bar.
void writeSceneCollisionLabels(const GraspNetLayout& layout, int scene,
                               const std::vector<CollisionSceneObject>& objects,
                               const EvalGripper& gripper, double maxWidth);

}  // namespace graspscope::io
