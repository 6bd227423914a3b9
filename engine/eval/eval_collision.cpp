// graspscope: engine/eval/eval_collision.cpp
#include "engine/eval/eval_collision.h"

#include <limits>

namespace graspscope {

const char* evalGripperPartName(EvalGripperPart part) {
  switch (part) {
    case EvalGripperPart::LeftFinger:
      return "left_finger";
    case EvalGripperPart::RightFinger:
      return "right_finger";
    case EvalGripperPart::Palm:
      return "palm";
  }
  return "unknown";
}

EvalSceneCloud poseEvalScene(const EvalFrame& f) {
  EvalSceneCloud s;
  for (std::size_t i = 0; i < f.objects.size(); ++i) {
    const Eigen::Matrix3d R = f.poses[i].block<3, 3>(0, 0);
    const Eigen::Vector3d t = f.poses[i].block<3, 1>(0, 3);
    const std::size_t begin = s.points.size();
    for (const auto& p : f.objects[i]->sampledPoints) {
      s.points.push_back(R * p + t);
      s.source.push_back(static_cast<int>(i));
    }
    s.objectRange.emplace_back(begin, s.points.size());
  }
  for (const auto& p : f.tablePoints) {
    s.points.push_back(p);
    s.source.push_back(-1);
  }
  return s;
}

std::vector<std::size_t> cropAroundObject(const EvalSceneCloud& scene, std::size_t object,
                                          double margin) {
  const auto [begin, end] = scene.objectRange[object];
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (std::size_t k = begin; k < end; ++k) {
    lo = lo.cwiseMin(scene.points[k]);
    hi = hi.cwiseMax(scene.points[k]);
  }
  std::vector<std::size_t> crop;
  for (std::size_t k = 0; k < scene.points.size(); ++k) {
    const Eigen::Vector3d& p = scene.points[k];
    if ((p.array() > lo.array() - margin).all() && (p.array() < hi.array() + margin).all())
      crop.push_back(k);
  }
  return crop;
}

void checkEvalCollision(const Grasp& g, int object, const EvalSceneCloud& scene,
                        const std::vector<std::size_t>& crop, const EvalOptions& o,
                        GraspEvalVerdict& v, EvalCollisionPoints* points) {
  const Eigen::Matrix3d& R = g.rotation;
  const double w = g.width, d = g.depth, h = o.height / 2, fw = o.fingerWidth, base = o.depthBase;
  for (std::size_t k : crop) {
    const Eigen::Vector3d q = R.transpose() * (scene.points[k] - g.translation);
    if (!(q.z() > -h && q.z() < h)) continue;
    const bool alongFingers = q.x() > -base && q.x() < d;
    const bool outerLeft = q.y() > -(w / 2 + fw), innerLeft = q.y() < -w / 2;
    const bool outerRight = q.y()<w / 2 + fw, innerRight = q.y()> w / 2;
    const bool left = alongFingers && outerLeft && innerLeft;
    const bool right = alongFingers && outerRight && innerRight;
    const bool bottom = outerLeft && outerRight && q.x() > -(base + fw) && q.x() < -base;
    const bool inner = alongFingers && !innerLeft && !innerRight;
    if (inner) ++v.innerPoints;
    if (left) ++v.leftPoints;
    if (right) ++v.rightPoints;
    if (bottom) ++v.bottomPoints;
    if (left || right || bottom) {
      const int src = scene.source[k];
      if (src < 0) {
        ++v.tablePoints;
      } else if (src == object) {
        ++v.ownObjectPoints;
      } else {
        ++v.otherObjectPoints;
      }
    }
    if (points) {
      if (inner) points->inner.push_back(k);
      if (left) points->hits.push_back({k, EvalGripperPart::LeftFinger});
      if (right) points->hits.push_back({k, EvalGripperPart::RightFinger});
      if (bottom) points->hits.push_back({k, EvalGripperPart::Palm});
    }
  }
}

}  // namespace graspscope
