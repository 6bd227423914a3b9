// graspscope: engine/grasp/grasp_selection.cpp
#include "engine/grasp/grasp_selection.h"

namespace graspscope {

GraspGroup subset(const GraspGroup& group, const std::vector<std::size_t>& indices) {
  GraspGroup out;
  out.reserve(indices.size());
  for (auto i : indices)
    out.push_back(group[i]);
  return out;
}

GraspSelection selectGrasps(const GraspGroup& grasps, const GraspSelectionOptions& o) {
  GraspSelection s;
  s.input = grasps.size();
  std::vector<std::size_t> order = o.nms ? graspNms(grasps, o.nmsThresholds) : orderByScore(grasps);
  s.afterNms = order.size();
  if (o.minScore)
    std::erase_if(order, [&](std::size_t i) { return grasps[i].score < *o.minScore; });

  std::vector<GraspCollision> checks;
  if (o.collisionCheck) checks = o.collisionCheck(subset(grasps, order));
  std::size_t survivors = 0;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const bool collided = !checks.empty() && checks[k].collides;
    if (collided && o.dropCollided) continue;
    ++survivors;
    if (o.topK && s.indices.size() >= o.topK) continue;
    s.indices.push_back(order[k]);
    s.flagged.push_back(collided);
    if (!checks.empty()) s.collisions.push_back(checks[k]);
  }
  s.afterCollision = survivors;
  return s;
}

}  // namespace graspscope
