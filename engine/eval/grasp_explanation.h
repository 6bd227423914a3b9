// graspscope: engine/eval/grasp_explanation.h — why one grasp of a dump scored what it did: the
// evaluator's verdict row with what stands behind each of its numbers (the grasp that suppressed
// it, its place in its object's list, the scene points that hit each gripper part, the contacts
// with their normals and cones, the AP its ranked position earned or lost).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "engine/eval/ap_decomposition.h"
#include "engine/eval/eval_collision.h"
#include "engine/eval/grasp_evaluation.h"

namespace graspscope {

/// A scene point of the evaluator's model inside a gripper part.
struct ExplainedHit {
  Eigen::Vector3d point;  ///< camera frame
  EvalGripperPart part = EvalGripperPart::LeftFinger;
  int object = -1;  ///< index into EvalFrame::objects, −1 for the table
};

/// Everything behind one verdict row. Verdict values are the evaluation's own, bit for bit.
struct GraspExplanation {
  std::size_t row = 0;
  Grasp grasp;               ///< as read from the dump
  Grasp evaluated;           ///< as evaluated (width clipped to [0, maxWidth])
  GraspEvalVerdict verdict;  ///< the evaluation's row for it

  // NMS: the kept grasp that removed it (−1 when it survived) and how close it was.
  long suppressedBy = -1;
  Grasp suppressor;  ///< that grasp as evaluated (when suppressedBy ≥ 0)
  double suppressorDistance = 0, suppressorAngle = 0;  ///< metres, radians
  // Per-object cap: its place among its object's NMS survivors by score (0-based), of how many.
  int objectPlace = -1;
  std::size_t objectCandidates = 0;
  /// The top-K cut: the K-th best score after the cap (grasps below it were cut); NaN when
  /// fewer than K were left.
  double topKScore = 0;

  std::vector<ExplainedHit> hits;            ///< collision (evaluated grasps only)
  std::vector<Eigen::Vector3d> innerPoints;  ///< between the fingers (evaluated grasps only)

  /// The smallest μ of kEvalFrictions at which it is in force closure, if any.
  std::optional<double> minMu;
  /// Cone half-angles atan(μ) per kEvalFrictions, against the contacts' angles.
  std::array<double, 6> coneHalfAngles{};

  /// Its ranked position's weight w_rank (0 when it holds no position of the top K).
  double rankWeight = 0;
  /// AP its position earned at each μ (w_rank when it succeeds there), and the mean over μ:
  /// its part of the frame's AP (the frame's AP is the sum of these over its positions).
  std::array<double, 6> earnedPerMu{};
  double apContribution = 0;
  /// AP its position lost (w_rank per failed μ, averaged) and why; nullopt when it holds no
  /// position or earns at every μ.
  double apLost = 0;
  std::optional<LossCause> lossCause;
};

/// Explains row `row` of `input`, evaluated on `frame` into `evaluation` (evaluateFrame's result
/// for the same grasps, frame and options). Throws graspscope::Error when `row` is out of range,
/// naming the number of rows.
GraspExplanation explainGrasp(const GraspGroup& input, const EvalFrame& frame,
                              const FrameEvaluation& evaluation, std::size_t row,
                              const EvalOptions& options = {});

}  // namespace graspscope
