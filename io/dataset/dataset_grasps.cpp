// graspscope: io/dataset/dataset_grasps.cpp
#include "io/dataset/dataset_grasps.h"

#include <filesystem>

#include "engine/core/error.h"
#include "engine/grasp/label_grasps.h"
#include "io/formats/annotation_xml.h"
#include "io/formats/grasp_label_files.h"
#include "io/formats/npy_stream.h"

namespace graspscope::io {

GraspGroup loadFrameGrasps(const GraspNetLayout& layout, int scene, const std::string& camera,
                           int frame, double friction) {
  const std::vector<int> ids = readObjectIdList(layout.objectIdListPath(scene));
  const std::vector<AnnotatedObject> objects =
      readAnnotations(layout.annotationPath(scene, camera, frame));
  if (objects.size() != ids.size())
    throw Error(layout.annotationPath(scene, camera, frame),
                "lists " + std::to_string(objects.size()) + " objects but object_id_list.txt has " +
                    std::to_string(ids.size()));
  const std::string collisionPath = layout.collisionLabelPath(scene);
  const bool haveCollision = std::filesystem::exists(collisionPath);
  GraspGroup out;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    GraspLabelReader labels(layout.graspLabelPath(objects[i].objId));
    std::unique_ptr<NpzMemberStream> collision;
    if (haveCollision) {
      collision = std::make_unique<NpzMemberStream>(collisionPath, "arr_" + std::to_string(i));
      if (collision->shape().empty() || collision->shape()[0] != labels.points().size())
        throw Error(
            collisionPath + "[arr_" + std::to_string(i) + "]",
            "has " + std::to_string(collision->shape().empty() ? 0 : collision->shape()[0]) +
                " points but the grasp labels of model " + std::to_string(objects[i].objId) +
                " have " + std::to_string(labels.points().size()));
    }
    std::vector<float> offsets, scores;
    std::vector<std::uint8_t> self, sceneCollision;
    std::size_t done = 0;
    while (labels.next(64, offsets, scores, self)) {
      LabelBatch b;
      b.points = &labels.points();
      b.first = done;
      b.count = scores.size() / kLabelGraspsPerPoint;
      b.offsets = offsets.data();
      b.scores = scores.data();
      if (collision) {
        collision->readRows(b.count, sceneCollision);
        b.sceneCollision = sceneCollision.data();
      }
      b.objectToCamera = objects[i].pose();
      b.modelId = objects[i].objId;
      appendLabelGrasps(b, friction, out);
      done += b.count;
    }
  }
  return out;
}

}  // namespace graspscope::io
