// graspscope: engine/gsnet/training_labels.h — GSNet's training targets from GraspNet labels:
// process_grasp_labels + match_grasp_view_and_label (reference §6.7).
//
// The reference gathers (1024, 300, 12, 4) scores, widths and (1024, 300, 3, 3) rotations per
// sample. Here nothing per seed × view is materialised: each seed keeps a reference to its
// nearest label point (object, row) and every view lookup goes through the object's view
// re-indexing, straight into the caller's label arrays.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <span>
#include <vector>

#include "engine/gsnet/gsnet_constants.h"

namespace graspscope::gsnet {

/// One object's labels in a sample, as GSNet's dataset hands them over. The spans are not owned
/// and must outlive every call that takes this object.
struct ObjectGraspLabels {
  /// Object → camera pose [R | t] (meta `poses`, float32).
  Eigen::Matrix<float, 3, 4> pose = Eigen::Matrix<float, 3, 4>::Identity();
  /// Np label points in the object frame.
  std::span<const Eigen::Vector3f> points;
  /// Np × 300 × 12 × 4 friction coefficients μ, row-major, collisions already set to 0
  /// (−1 = no force closure at any μ).
  std::span<const float> scores;
  /// Np × 300 × 12 × 4 gripper widths in metres.
  std::span<const float> widths;
};

/// Step 2, view re-indexing: for each template view j, the label view k whose rotated vector
/// R·v_k is nearest to v_j (k = 1 nearest neighbour, the k-d tree's choice on exact ties), so
/// that label data at view k describes camera-frame template view j. Identity → 0, 1, 2, ….
std::vector<int> reindexLabelViews(const Eigen::Matrix3f& poseRotation);

/// Seeds matched to their label points, with the view-wise graspness (steps 1–4).
struct SeedGraspLabels {
  /// Per object: reindexLabelViews of its pose (300 entries each).
  std::vector<std::vector<int>> viewIndex;
  /// Per object: 300 label view rotations R_P · viewpoint_matrix(−v_viewIndex[j], 0).
  std::vector<std::vector<Eigen::Matrix3f>> viewRotations;
  /// Per seed: the object and the row (in that object) of its nearest label point.
  std::vector<int> object;
  std::vector<int> labelPoint;
  /// Per seed: that label point in the camera frame (`batch_grasp_point`).
  std::vector<Eigen::Vector3f> points;
  /// Seeds × 300 `batch_grasp_view_graspness`: the fraction of a view's 48 grasps with
  /// 0 < μ ≤ 0.6, min–max normalised per seed as (g − min)/(max − min + 1e−5), float32.
  std::vector<float> viewGraspness;
};

/// Steps 1–4: transforms every object's label points by its pose, re-indexes its views, finds
/// each seed's nearest label point across all objects (k-d tree; exact ties are the tree's
/// choice) and computes the view graspness. Objects without points take no part. Throws
/// graspscope::Error when an object's arrays do not have Np × 14400 values or when seeds are
/// given but no object has a label point (the reference fails there too).
SeedGraspLabels assignSeedLabels(std::span<const ObjectGraspLabels> objects,
                                 std::span<const Eigen::Vector3f> seeds);

/// Steps 5–6 for one sample: each seed's labels at its chosen top view.
struct MatchedGraspLabels {
  /// Seeds × 12 × 4 μ, with 0 where μ ≤ 0 or width > 0.1 (the score mask). Turn a batch of
  /// these into targets with toScoreTargets.
  std::vector<float> scores;
  /// Seeds × 12 × 4 label widths in metres, unmasked (the width loss only looks where the
  /// score target is positive).
  std::vector<float> widths;
  /// Per seed: the label view rotation CloudCrop uses during training.
  std::vector<Eigen::Matrix3f> viewRotations;
};

/// Gathers, for each seed, the 48 masked scores, widths and the rotation at template view
/// topViews[i] (sampled by the ApproachNet during training). Throws graspscope::Error on a size
/// mismatch or a view index outside 0..299.
MatchedGraspLabels matchTopViews(const SeedGraspLabels& labels,
                                 std::span<const ObjectGraspLabels> objects,
                                 std::span<const int> topViews);

/// What toScoreTargets found over the batch.
struct ScoreTargetRange {
  float uMax = 0.0f;  ///< largest μ (including zeros)
  float uMin = 0.0f;  ///< smallest positive μ; 0 when none
  std::size_t positives = 0;
};

/// Step 7 over a whole batch (one span per sample, e.g. each MatchedGraspLabels::scores):
/// with u_max = the largest value and u_min = the smallest positive one across all spans,
/// every positive μ becomes log(u_max/μ)/(log(u_max/u_min) + 1e−6) in float32, in place;
/// non-positive values stay as they are (0 after the score mask).
ScoreTargetRange toScoreTargets(std::span<const std::span<float>> batch);

}  // namespace graspscope::gsnet
