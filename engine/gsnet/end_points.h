// graspscope: engine/gsnet/end_points.h — GSNet's end_points as plain types: the one result of a
// forward pass that every part shares. The plugin fills it (GsnetOutput), a bundle file holds
// it (io::PredictionBundle), the picture draws it and Python returns it.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "engine/grasp/grasp.h"

namespace graspscope::gsnet {

/// What one forward pass produced, with GSNet's end_points meanings (reference §6.5). Every
/// array may be empty; present ones agree in size.
struct EndPoints {
  std::vector<Eigen::Vector3f> points;  ///< point_clouds: the network's input (camera frame)
  std::vector<float> objectness;        ///< P(object) per point (softmax of the two logits)
  /// objectness_score as the network gave it: (2, N) logits, background row then object row
  /// (empty when a bundle had only probabilities to give).
  std::vector<float> objectnessLogits;
  std::vector<float> graspness;        ///< graspness_score per point
  std::vector<Eigen::Vector3f> seeds;  ///< xyz_graspable (M ≤ 1024; repeats when short)
  std::vector<float> viewScores;       ///< M × 300 view_score
  std::vector<int> topViews;           ///< M grasp_top_view_inds
  std::vector<float> graspScores;      ///< M × 12 × 4 grasp_score_pred
  std::vector<float> graspWidths;      ///< M × 12 × 4, metres (grasp_width_pred / 10)
  GraspGroup grasps;                   ///< pred_decode (§6.6), seed order

  std::size_t pointCount() const { return points.size(); }
  std::size_t seedCount() const { return seeds.size(); }
};

/// How a forward pass went: what no end_points key holds.
struct ForwardStats {
  std::size_t graspableCount = 0;  ///< points passing objectness and graspness > 0.1
  /// Milliseconds: sampling + voxels, backbone + graspable head, FPS, view head, grouping,
  /// operation head, decode.
  double msSample = 0, msBackbone = 0, msFps = 0, msView = 0, msGroup = 0, msOperation = 0,
         msDecode = 0;
};

/// A forward pass as the plugin returns it: the end_points and how they were made.
struct GsnetOutput : EndPoints, ForwardStats {};

}  // namespace graspscope::gsnet
