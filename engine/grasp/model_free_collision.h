// graspscope: engine/grasp/model_free_collision.h — graspnet-baseline's model-free collision
// detector (reference §6.11), on a spatial hash instead of a dense grasps × points array.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "engine/geometry/voxel_grid.h"
#include "engine/grasp/grasp.h"
#include "engine/grasp/gripper.h"

namespace graspscope {

/// The parts of the detector's gripper, in the order of GraspCollision::partPoints.
enum class GripperPart { LeftFinger = 0, RightFinger = 1, Palm = 2, ApproachCorridor = 3 };
inline constexpr int kGripperPartCount = 4;
const char* gripperPartName(GripperPart part);

/// detect() parameters; the defaults are what graspnet-baseline and GSNet call it with.
struct CollisionOptions {
  double approachDistance = 0.05;    ///< corridor behind the palm (at least the finger width)
  double collisionThreshold = 0.01;  ///< collide when scene voxels / gripper volume exceeds this
  double emptyThreshold = 0.01;      ///< empty when inner voxels / inner volume is below this
  friend bool operator==(const CollisionOptions&, const CollisionOptions&) = default;
};

/// What the detector found for one grasp.
struct GraspCollision {
  bool collides = false;
  bool empty = false;
  std::array<int, kGripperPartCount> partPoints{};  ///< scene voxels inside each part
  int innerPoints = 0;                              ///< scene voxels between the fingers
  double iou = 0;         ///< all parts' voxels / gripper volume in voxels
  double emptyRatio = 0;  ///< inner voxels / inner volume in voxels
  /// The part holding the most scene voxels (meaningful when collides).
  GripperPart worstPart() const;
};

/// A scene voxel that lies in a grasp's gripper, for inspectors.
struct PointInGripper {
  std::size_t index;  ///< into voxelPoints()
  int part;           ///< GripperPart, or -1 for "between the fingers"
};

class ModelFreeCollisionDetector {
 public:
  /// Voxel-downsamples the scene (Open3D semantics, centroid per voxel) and indexes it.
  ModelFreeCollisionDetector(const std::vector<Eigen::Vector3d>& scene, double voxelSize,
                             const DetectorGripper& gripper);
  /// For tests: use these points as the already-downsampled scene.
  static ModelFreeCollisionDetector fromVoxelPoints(std::vector<Eigen::Vector3d> voxels,
                                                    double voxelSize,
                                                    const DetectorGripper& gripper);

  /// One verdict per grasp, in input order (parallel over grasps).
  std::vector<GraspCollision> detect(const GraspGroup& grasps,
                                     const CollisionOptions& options = {}) const;
  GraspCollision detect(const Grasp& grasp, const CollisionOptions& options = {}) const;
  /// The scene voxels inside a grasp's gripper and between its fingers.
  std::vector<PointInGripper> pointsInGripper(const Grasp& grasp,
                                              const CollisionOptions& options = {}) const;

  const std::vector<Eigen::Vector3d>& voxelPoints() const { return grid_.points(); }
  double voxelSize() const { return voxel_; }

 private:
  ModelFreeCollisionDetector(std::vector<Eigen::Vector3d> voxels, double voxelSize,
                             const DetectorGripper& gripper, int);
  template <class Visit>
  void visit(const Grasp& g, double approach, Visit visitPoint) const;

  double voxel_;
  DetectorGripper gripper_;
  PointHashGrid grid_;
};

}  // namespace graspscope
