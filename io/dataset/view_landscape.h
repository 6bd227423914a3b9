// graspscope: io/dataset/view_landscape.h — the 300-view graspness landscape of one point of a
// dataset frame (GSNet's view graspness, reference §6.7), with the grasps behind every view.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/graspness/graspness.h"
#include "io/dataset/graspnet_layout.h"

namespace graspscope::io {

struct ViewLandscapeOptions {
  double friction = 0.6;  ///< GSNet counts a view's grasps with 0 < μ ≤ 0.6
  GraspnessMeasure measure = GraspnessMeasure::FeasibleRatio;
  bool sceneCollision = true;  ///< zero colliding grasps (when collision labels exist)
};

/// A point's view landscape: its nearest label point, the template views in the camera frame,
/// their normalised graspness, and that label point's 14,400 labels.
struct ViewLandscape {
  Eigen::Vector3f query = Eigen::Vector3f::Zero();       ///< the point asked about (camera frame)
  Eigen::Vector3f labelPoint = Eigen::Vector3f::Zero();  ///< its nearest label point (camera frame)
  double labelDistance = 0;
  double labelSpacing = 0;  ///< from the label point to the nearest other of its model's
  int objectIndex = -1, modelId = -1, labelIndex = -1;
  std::vector<Eigen::Vector3f>
      views;                     ///< 300 template views, camera frame (GSNet's float64 lattice)
  std::vector<int> viewIndex;    ///< template view j → label view re-indexed by the object's pose
  std::vector<float> graspness;  ///< per template view, normalised per point
  int bestView = 0;
  std::vector<float> scores, widths;    ///< 14,400 each, label order (view, angle, depth)
  std::vector<std::uint8_t> collision;  ///< scene collision (or the object's own when none)

  /// The farthest a point may be from its label point (groundTruthReach of the spacing).
  double reach() const { return groundTruthReach(labelSpacing); }
  /// False when the label point is too far away to speak for the point asked about.
  bool hasGroundTruth() const { return labelDistance <= reach(); }

  /// μ, width and collision of (angle, depth) behind template view j.
  float score(int view, int angle, int depth) const;
  float width(int view, int angle, int depth) const;
  bool collides(int view, int angle, int depth) const;
};

/// Computes the landscape of `point` (camera frame of the frame).
ViewLandscape computeViewLandscape(const GraspNetLayout& layout, int scene,
                                   const std::string& camera, int frame,
                                   const Eigen::Vector3f& point,
                                   const ViewLandscapeOptions& options = {});

/// The landscape as JSON: the point, its label point, per view the direction, graspness and the
/// 12 × 4 tables of μ, width and collision.
std::string viewLandscapeJson(const ViewLandscape& landscape);

}  // namespace graspscope::io
