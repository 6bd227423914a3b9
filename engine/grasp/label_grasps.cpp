// graspscope: engine/grasp/label_grasps.cpp
#include "engine/grasp/label_grasps.h"

#include "engine/grasp/grasp_grid.h"

namespace graspscope {

void appendLabelGrasps(const LabelBatch& b, double friction, GraspGroup& out) {
  static const std::vector<Eigen::Vector3f> views =
      generateViews(kNumViews, ViewPrecision::GraspNetApiFloat32);
  const int perPoint = kNumViews * kNumAngles * kNumDepths;
  const Eigen::Matrix3d rp = b.objectToCamera.topLeftCorner<3, 3>();
  const Eigen::Vector3d tp = b.objectToCamera.topRightCorner<3, 1>();
  for (std::size_t k = 0; k < b.count; ++k) {
    const Eigen::Vector3f translation =
        (rp * (*b.points)[b.first + k].cast<double>() + tp).cast<float>();
    for (int g = 0; g < perPoint; ++g) {
      const std::size_t i = k * perPoint + static_cast<std::size_t>(g);
      const float mu = b.scores[i];
      if (!(mu > 0.f && mu <= static_cast<float>(friction))) continue;
      if (b.sceneCollision && b.sceneCollision[i]) continue;
      const int view = g / (kNumAngles * kNumDepths);
      const float* off = b.offsets + 3 * i;
      const Eigen::Matrix3f local = viewpointToMatrix(-views[view].cast<double>(), off[0]);
      Grasp grasp;
      grasp.score = static_cast<double>(1.1f - mu);
      grasp.width = off[2];
      grasp.height = 0.02f;
      grasp.depth = off[1];
      grasp.rotation = (rp.cast<float>() * local).cast<double>();
      grasp.translation = translation.cast<double>();
      grasp.objectId = b.modelId;
      out.push_back(grasp);
    }
  }
}

}  // namespace graspscope
