// graspscope: engine/grasp/grasp_selection.cpp
#include "engine/grasp/grasp_selection.h"

#include <cstdio>
#include <map>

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
  s.nmsApplied = o.nms;
  if (o.minScore) {
    std::erase_if(order, [&](std::size_t i) { return grasps[i].score < *o.minScore; });
    s.minScoreApplied = true;
    s.minScore = *o.minScore;
  }
  s.afterMinScore = order.size();
  if (o.perObject > 0) {
    std::map<double, std::size_t> perId;
    std::erase_if(order, [&](std::size_t i) { return ++perId[grasps[i].objectId] > o.perObject; });
  }
  s.perObject = o.perObject;
  s.afterPerObject = order.size();
  s.collisionChecked = static_cast<bool>(o.collisionCheck);
  s.collidedDropped = s.collisionChecked && o.dropCollided;
  s.topK = o.topK;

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

std::string describeSelection(const GraspSelection& s) {
  std::string text = std::to_string(s.input) + " read";
  if (s.nmsApplied) text += ", " + std::to_string(s.afterNms) + " after NMS";
  if (s.minScoreApplied) {
    char floor[48];
    std::snprintf(floor, sizeof floor, "%.4g", s.minScore);
    text += ", " + std::to_string(s.afterMinScore) + " with score >= " + floor;
  }
  if (s.perObject)
    text += ", " + std::to_string(s.afterPerObject) + " with at most " +
            std::to_string(s.perObject) + " per object";
  if (s.collisionChecked) {
    std::size_t flagged = 0;
    for (bool f : s.flagged)
      flagged += f ? 1 : 0;
    text += s.collidedDropped
                ? ", " + std::to_string(s.afterCollision) + " after the collision filter"
                : ", " + std::to_string(flagged) + " of those drawn flagged as collided";
  }
  text += ", " + std::to_string(s.indices.size()) + " drawn";
  if (s.topK) text += " (top " + std::to_string(s.topK) + ")";
  return text;
}

}  // namespace graspscope
