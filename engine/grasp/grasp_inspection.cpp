// graspscope: engine/grasp/grasp_inspection.cpp
#include "engine/grasp/grasp_inspection.h"

#include <cstdio>

namespace graspscope {

GraspInspection inspectGrasp(std::size_t index, const Grasp& grasp,
                             const ModelFreeCollisionDetector& detector,
                             const CollisionOptions& options) {
  GraspInspection g;
  g.index = index;
  g.grasp = grasp;
  g.collision = detector.detect(grasp, options);
  const auto& voxels = detector.voxelPoints();
  for (const PointInGripper& p : detector.pointsInGripper(grasp, options)) {
    const Eigen::Vector3f q = voxels[p.index].cast<float>();
    if (p.part < 0) {
      g.pointsBetweenFingers.push_back(q);
    } else {
      g.pointsInParts[static_cast<std::size_t>(p.part)].push_back(q);
    }
  }
  const GraspCollision& c = g.collision;
  char ratio[96];
  std::snprintf(ratio, sizeof ratio, " (%.4f of the gripper volume, threshold %.4f)", c.iou,
                options.collisionThreshold);
  g.verdicts.emplace_back("collision", c.collides ? std::string("collides, mostly ") +
                                                        gripperPartName(c.worstPart()) + ratio
                                                  : std::string("free") + ratio);
  std::snprintf(ratio, sizeof ratio, " (%.4f of the space between the fingers, threshold %.4f)",
                c.emptyRatio, options.emptyThreshold);
  g.verdicts.emplace_back("empty", std::string(c.empty ? "empty" : "holds points") + ratio);
  return g;
}

}  // namespace graspscope
