// graspscope: engine/eval/eval_collision.h — the scene of graspnetAPI's collision_detection (every
// object's sampled points posed, then the table) and the check of one grasp against it. The
// evaluation counts; an explanation also asks which points hit which gripper part.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <utility>
#include <vector>

#include "engine/eval/grasp_evaluation.h"

namespace graspscope {

/// The evaluator's scene of one frame, in the camera frame.
struct EvalSceneCloud {
  std::vector<Eigen::Vector3d> points;
  std::vector<int> source;  ///< object index of EvalFrame::objects, −1 for the table
  std::vector<std::pair<std::size_t, std::size_t>> objectRange;  ///< [begin, end) per object
};

/// Poses every object's sampled points into the camera, then appends the table.
EvalSceneCloud poseEvalScene(const EvalFrame& frame);

/// The scene points inside the posed object's axis-aligned box ± margin (strict), as
/// collision_detection crops them.
std::vector<std::size_t> cropAroundObject(const EvalSceneCloud& scene, std::size_t object,
                                          double margin);

/// The gripper parts of the evaluator's collision model.
enum class EvalGripperPart : int { LeftFinger = 0, RightFinger = 1, Palm = 2 };
const char* evalGripperPartName(EvalGripperPart part);

/// A scene point inside a gripper part.
struct EvalCollisionHit {
  std::size_t point = 0;  ///< index into EvalSceneCloud::points
  EvalGripperPart part = EvalGripperPart::LeftFinger;
};

/// What an explanation wants beyond the counts: the hits (a point inside two parts is listed
/// once per part) and the points between the fingers.
struct EvalCollisionPoints {
  std::vector<EvalCollisionHit> hits;
  std::vector<std::size_t> inner;
};

/// collision_detection for one grasp (its width already clipped) against the points `crop` of
/// `scene`: adds the part and source counts to `verdict`, and when `points` is given, the
/// indices behind them.
void checkEvalCollision(const Grasp& grasp, int object, const EvalSceneCloud& scene,
                        const std::vector<std::size_t>& crop, const EvalOptions& options,
                        GraspEvalVerdict& verdict, EvalCollisionPoints* points = nullptr);

}  // namespace graspscope
