// graspscope: engine/grasp/label_grasps.h — GraspNet labels turned into camera-frame grasps,
// as graspnetAPI's GraspNet.loadGrasp(format='6d') does (reference §2.4).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "engine/grasp/grasp.h"

namespace graspscope {

/// One batch of an object's labels and how to place it in a frame.
struct LabelBatch {
  const std::vector<Eigen::Vector3f>* points;  ///< all label points of the object (object frame)
  std::size_t first = 0, count = 0;            ///< which points this batch covers
  const float* offsets = nullptr;              ///< count × 14400 × (angle, depth, width)
  const float* scores = nullptr;  ///< count × 14400 friction coefficients μ (−1 = none)
  const std::uint8_t* sceneCollision = nullptr;  ///< count × 14400, or null (no collision labels)
  Eigen::Matrix4d objectToCamera = Eigen::Matrix4d::Identity();
  int modelId = 0;  ///< 0-based, written to object_id
};

/// Appends the grasps of a batch with 0 < μ ≤ frictionThreshold that do not collide with the
/// scene: translation = P·point, R = R_P·viewpointToMatrix(−view, angle), width and depth
/// from the offsets, height 0.02, score 1.1 − μ, object_id = model id. Rows go through
/// float32 like the reference's arrays.
void appendLabelGrasps(const LabelBatch& batch, double frictionThreshold, GraspGroup& out);

}  // namespace graspscope
