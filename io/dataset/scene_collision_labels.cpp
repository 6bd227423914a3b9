// graspscope: io/dataset/scene_collision_labels.cpp
#include "io/dataset/scene_collision_labels.h"

#include "engine/core/parallel.h"
#include "engine/core/progress.h"
#include "engine/synth/scene_collision.h"
#include "io/formats/grasp_label_files.h"

namespace graspscope::io {

void writeSceneCollisionLabels(const GraspNetLayout& layout, int scene,
                               const std::vector<CollisionSceneObject>& objects,
                               const EvalGripper& gripper, double maxWidth) {
  std::vector<std::vector<Eigen::Vector3f>> posed;
  for (const auto& o : objects)
    posed.push_back(o.collisionPoints);
  const SceneCollisionLabeler labeler(posed, gripper, maxWidth);
  CollisionLabelWriter writer(layout.collisionLabelPath(scene));
  for (std::size_t k = 0; k < objects.size(); ++k) {
    GraspLabelReader labels(layout.graspLabelPath(objects[k].modelId));
    writer.beginObject(k, labels.points().size());
    Progress progress(
        "collision labels, scene " + std::to_string(scene) + " object " + std::to_string(k),
        labels.points().size());
    std::vector<float> offsets, scores;
    std::vector<std::uint8_t> self, out;
    std::size_t done = 0;
    while (labels.next(32, offsets, scores, self)) {
      const std::size_t n = scores.size() / kGraspsPerPoint;
      out.assign(n * kGraspsPerPoint, 0);
      parallelFor(
          n,
          [&](std::size_t i0, std::size_t i1) {
            for (std::size_t i = i0; i < i1; ++i)
              labeler.label(static_cast<int>(k), objects[k].objectToTable,
                            labels.points()[done + i], offsets.data() + i * kGraspsPerPoint * 3,
                            self.data() + i * kGraspsPerPoint, out.data() + i * kGraspsPerPoint);
          },
          1);
      writer.append(n, out.data());
      done += n;
      progress.advance(n);
    }
  }
  writer.finish();
}

}  // namespace graspscope::io
