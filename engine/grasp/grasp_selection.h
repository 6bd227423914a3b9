// graspscope: engine/grasp/grasp_selection.h — which grasps a picture shows.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "engine/grasp/grasp.h"
#include "engine/grasp/grasp_nms.h"
#include "engine/grasp/model_free_collision.h"

namespace graspscope {

/// The display pipeline of `render --grasps`: NMS, then the collision check, then the
/// top-K by score (as graspnetAPI's demos do: nms → sort_by_score → top 50).
struct GraspSelectionOptions {
  bool nms = false;
  NmsThresholds nmsThresholds;
  /// Checks the grasps that survive NMS; empty = no collision check.
  std::function<std::vector<GraspCollision>(const GraspGroup&)> collisionCheck;
  bool dropCollided = true;  ///< false: keep collided grasps, flagged
  std::size_t topK = 50;     ///< 0 = all
  /// At most this many grasps per object id (the evaluator's per-object cap, applied after NMS
  /// and the score floor, in score order), so the top-K spread over the objects; 0 = no cap.
  std::size_t perObject = 0;
  std::optional<double> minScore;  ///< drop grasps scoring below this
};

/// The selected grasps in drawing order (score descending) with what happened on the way.
struct GraspSelection {
  std::vector<std::size_t> indices;        ///< into the input group
  std::vector<bool> flagged;               ///< per selected grasp: collided (kept, flagged)
  std::vector<GraspCollision> collisions;  ///< per selected grasp, when checked
  std::size_t input = 0, afterNms = 0, afterCollision = 0;
  std::size_t afterMinScore = 0;   ///< after NMS and the score floor
  std::size_t afterPerObject = 0;  ///< after the per-object cap (perObject > 0)
  std::size_t perObject = 0;
  /// Which steps ran (so a log names only those): NMS, the score floor, the collision check,
  /// and whether collided grasps were dropped (else flagged); the top-K cap (0 = none).
  bool nmsApplied = false, minScoreApplied = false, collisionChecked = false,
       collidedDropped = false;
  double minScore = 0;
  std::size_t topK = 0;
};

/// "629 read, 41 after NMS, 38 after the collision filter, 38 drawn (top 50)": each step that
/// ran, with the count after it.
std::string describeSelection(const GraspSelection& selection);

GraspSelection selectGrasps(const GraspGroup& grasps, const GraspSelectionOptions& options);

/// The grasps of `group` at `indices`, in that order.
GraspGroup subset(const GraspGroup& group, const std::vector<std::size_t>& indices);

}  // namespace graspscope
