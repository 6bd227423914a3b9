// graspscope: engine/grasp/model_free_collision.cpp
#include "engine/grasp/model_free_collision.h"

#include <algorithm>
#include <cmath>

#include "engine/core/parallel.h"

namespace graspscope {

const char* gripperPartName(GripperPart part) {
  switch (part) {
    case GripperPart::LeftFinger:
      return "left finger";
    case GripperPart::RightFinger:
      return "right finger";
    case GripperPart::Palm:
      return "palm";
    case GripperPart::ApproachCorridor:
      return "approach corridor";
  }
  return "?";
}

GripperPart GraspCollision::worstPart() const {
  return static_cast<GripperPart>(std::max_element(partPoints.begin(), partPoints.end()) -
                                  partPoints.begin());
}

ModelFreeCollisionDetector::ModelFreeCollisionDetector(const std::vector<Eigen::Vector3d>& scene,
                                                       double voxelSize,
                                                       const DetectorGripper& gripper)
    : ModelFreeCollisionDetector(voxelDownSample(scene, voxelSize), voxelSize, gripper, 0) {}

ModelFreeCollisionDetector::ModelFreeCollisionDetector(std::vector<Eigen::Vector3d> voxels,
                                                       double voxelSize,
                                                       const DetectorGripper& gripper, int)
    : voxel_(voxelSize), gripper_(gripper), grid_(voxels, std::max(voxelSize, 0.005)) {}

ModelFreeCollisionDetector ModelFreeCollisionDetector::fromVoxelPoints(
    std::vector<Eigen::Vector3d> voxels, double voxelSize, const DetectorGripper& gripper) {
  return ModelFreeCollisionDetector(std::move(voxels), voxelSize, gripper, 0);
}

// Calls visitPoint(index, part) for every scene voxel in a part (0–3) or between the fingers
// (-1), with the reference's inequalities and the same floating-point expressions.
template <class Visit>
void ModelFreeCollisionDetector::visit(const Grasp& g, double approach, Visit visitPoint) const {
  const double L = gripper_.fingerLength, f = gripper_.fingerWidth;
  const double h = g.height, d = g.depth, w = g.width;
  const double halfH = h / 2, halfW = w / 2, outer = w / 2 + f;
  const double tipBack = d - L, palmBack = d - L - f, corridorBack = d - L - f - approach;
  // World box of the gripper volume: x ∈ [corridorBack, d], |y| ≤ outer, |z| ≤ h/2.
  const Eigen::Vector3d localCenter(0.5 * (corridorBack + d), 0, 0);
  const Eigen::Vector3d half(0.5 * (d - corridorBack), outer, halfH);
  const Eigen::Vector3d c = g.rotation * localCenter + g.translation;
  const Eigen::Vector3d reach = g.rotation.cwiseAbs() * half + Eigen::Vector3d::Constant(1e-9);
  const Eigen::Matrix3d& R = g.rotation;
  grid_.forEachCandidate(c - reach, c + reach, [&](std::uint32_t i) {
    const Eigen::Vector3d p = grid_.points()[i] - g.translation;
    // q = (p − t)·R, as the reference's matmul of row vectors.
    const double qx = p.x() * R(0, 0) + p.y() * R(1, 0) + p.z() * R(2, 0);
    const double qy = p.x() * R(0, 1) + p.y() * R(1, 1) + p.z() * R(2, 1);
    const double qz = p.x() * R(0, 2) + p.y() * R(1, 2) + p.z() * R(2, 2);
    if (!(qz > -halfH && qz < halfH)) return;
    const bool alongFingers = qx > tipBack && qx < d;
    const bool inOuter = qy > -outer && qy < outer;
    if (alongFingers && qy > -outer && qy < -halfW) {
      visitPoint(i, 0);
    } else if (alongFingers && qy < outer && qy > halfW) {
      visitPoint(i, 1);
    } else if (inOuter && qx <= tipBack && qx > palmBack) {
      visitPoint(i, 2);
    } else if (inOuter && qx <= palmBack && qx > corridorBack) {
      visitPoint(i, 3);
    }
    if (alongFingers && qy >= -halfW && qy <= halfW) visitPoint(i, -1);
  });
}

GraspCollision ModelFreeCollisionDetector::detect(const Grasp& g, const CollisionOptions& o) const {
  const double approach = std::max(o.approachDistance, gripper_.fingerWidth);
  GraspCollision r;
  visit(g, approach, [&](std::uint32_t, int part) {
    if (part >= 0)
      ++r.partPoints[part];
    else
      ++r.innerPoints;
  });
  const double L = gripper_.fingerLength, f = gripper_.fingerWidth, h = g.height, w = g.width;
  const double cube = std::pow(voxel_, 3);
  const double lr = h * L * f / cube, bottom = h * (w + 2 * f) * f / cube,
               shifting = h * (w + 2 * f) * approach / cube;
  const double volume = lr * 2 + bottom + shifting;
  const int all = r.partPoints[0] + r.partPoints[1] + r.partPoints[2] + r.partPoints[3];
  r.iou = all / (volume + 1e-6);
  r.collides = r.iou > o.collisionThreshold;
  const double innerVolume = h * L * w / cube;
  r.emptyRatio = r.innerPoints / innerVolume;
  r.empty = r.emptyRatio < o.emptyThreshold;
  return r;
}

std::vector<GraspCollision> ModelFreeCollisionDetector::detect(const GraspGroup& grasps,
                                                               const CollisionOptions& o) const {
  std::vector<GraspCollision> out(grasps.size());
  parallelFor(grasps.size(), [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i)
      out[i] = detect(grasps[i], o);
  });
  return out;
}

std::vector<PointInGripper> ModelFreeCollisionDetector::pointsInGripper(
    const Grasp& g, const CollisionOptions& o) const {
  std::vector<PointInGripper> out;
  visit(g, std::max(o.approachDistance, gripper_.fingerWidth), [&](std::uint32_t i, int part) {
    out.push_back({i, part});
  });
  return out;
}

}  // namespace graspscope
