// graspscope: engine/synth/gripper_collision.h — does the evaluation gripper hit any of a set of
// points, for every angle and depth of one approach, without re-querying the points each time.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "engine/geometry/voxel_grid.h"
#include "engine/grasp/gripper.h"

namespace graspscope {

/// Collision of GraspNet's evaluation gripper (reference §4.3 step 7: fingers from −depthBase to
/// the tip, a palm behind them) with sample points. setPoint() and setApproach() collect the
/// points the gripper can reach at any angle, depth and width of one approach; setAngle() turns
/// them into gripper coordinates; collides() answers one (depth, width). The grid is queried
/// once per grasp point (setPoint), not once per view: that query was most of the label time.
class GripperSweep {
 public:
  GripperSweep(const PointHashGrid& points, const EvalGripper& gripper, double maxWidth,
               double maxDepth = 0.04);

  /// Collects, once per grasp point, every point the gripper can reach from any approach (a
  /// ball around it), skipping points whose owner (see setOwners) is `excludeOwner`.
  void setPoint(const Eigen::Vector3f& point, int excludeOwner = -1);
  /// Keeps the points of that ball in the cylinder the gripper sweeps around `approach`.
  void setApproach(const Eigen::Vector3f& approach);
  /// Owner (object index) of each point of the grid, for gather's exclusion.
  void setOwners(const std::vector<int>* owners) { owners_ = owners; }

  /// Gripper axes of the current angle (columns: approach, closing, height).
  void setAngle(const Eigen::Matrix3f& rotation);
  /// Whether the fingers (from −depthBase to `depth`) or the palm touch a point at this width.
  bool collides(double depth, double width) const;
  std::size_t candidateCount() const { return rel_.size(); }

 private:
  const PointHashGrid& points_;
  const std::vector<int>* owners_ = nullptr;

  EvalGripper g_;
  double maxWidth_, maxDepth_;
  Eigen::Vector3f point_ = Eigen::Vector3f::Zero();
  std::vector<Eigen::Vector3f> near_;  ///< points of the ball, relative to the grasp point
  std::vector<Eigen::Vector3f> rel_;   ///< candidates of the current approach
  std::vector<float> x_, y_, z_;       ///< candidates in gripper coordinates
};

}  // namespace graspscope
