// graspscope: io/dataset/graspness_files.cpp
#include "io/dataset/graspness_files.h"

#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <tuple>

#include "engine/core/error.h"
#include "engine/core/log.h"
#include "engine/geometry/kd_tree.h"
#include "engine/graspness/workspace_mask.h"
#include "io/dataset/dataset_frames.h"
#include "io/formats/annotation_xml.h"
#include "io/formats/grasp_label_files.h"
#include "io/formats/npy.h"

namespace graspscope::io {

SceneGraspness::SceneGraspness(const GraspNetLayout& layout, int scene, const GraspnessOptions& o)
    : scene_(scene) {
  if (!isValidFriction(o.friction))
    throw Error(layout.sceneDir(scene),
                "graspness needs a friction in (0, 1.2], not " + std::to_string(o.friction));
  const std::vector<int> ids = readObjectIdList(layout.objectIdListPath(scene));
  const std::string collisionPath = layout.collisionLabelPath(scene);
  if (o.sceneCollision && !std::filesystem::exists(collisionPath))
    throw Error(collisionPath,
                "no scene collision labels; pass --object-level to compute graspness without them");
  for (std::size_t i = 0; i < ids.size(); ++i) {
    GraspLabelReader labels(layout.graspLabelPath(ids[i]));
    std::unique_ptr<NpzMemberStream> collision;
    if (o.sceneCollision) {
      collision = std::make_unique<NpzMemberStream>(collisionPath, "arr_" + std::to_string(i));
      if (collision->shape().empty() || collision->shape()[0] != labels.points().size())
        throw Error(collisionPath + "[arr_" + std::to_string(i) + "]",
                    "does not match the label points of model " + std::to_string(ids[i]));
    }
    Object obj;
    obj.modelId = ids[i];
    obj.points = labels.points();
    obj.graspness.resize(obj.points.size());
    std::vector<float> offsets, scores;
    std::vector<std::uint8_t> self, sceneCollision;
    std::size_t done = 0;
    while (labels.next(64, offsets, scores, self)) {
      const std::size_t n = scores.size() / kLabelGraspsPerPoint;
      if (collision) collision->readRows(n, sceneCollision);
      labelPointGraspness(scores.data(), collision ? sceneCollision.data() : nullptr, n, o.friction,
                          o.measure, obj.graspness.data() + done);
      done += n;
    }
    objects_.push_back(std::move(obj));
  }
}

Eigen::Matrix4d cameraToTable(const GraspNetLayout& layout, int scene, const std::string& camera,
                              int frame) {
  const auto poses = readTransforms(layout.cameraPosesPath(scene, camera));
  if (frame < 0 || static_cast<std::size_t>(frame) >= poses.size())
    throw Error(layout.cameraPosesPath(scene, camera),
                "has no pose for frame " + std::to_string(frame));
  return readTransform(layout.cam0WrtTablePath(scene, camera)) *
         poses[static_cast<std::size_t>(frame)];
}

FrameGraspness computeFrameGraspness(const GraspNetLayout& layout, const SceneGraspness& scene,
                                     const std::string& camera, int frame) {
  FrameGraspness out;
  const int s = scene.scene();
  out.frame = loadDatasetFrame(layout, s, camera, frame);
  out.frame.mask = graspnetFrameMask(out.frame, cameraToTable(layout, s, camera, frame), 0.02);
  const BackProjection bp = backProject(out.frame);
  out.pixels = bp.pixelIndex;
  out.points = bp.cloud.positions;

  // Label points of every object in this frame's camera (the annotation XML's poses).
  const std::vector<AnnotatedObject> objects =
      readAnnotations(layout.annotationPath(s, camera, frame));
  if (objects.size() != scene.objects().size())
    throw Error(layout.annotationPath(s, camera, frame),
                "lists " + std::to_string(objects.size()) + " objects but the scene has " +
                    std::to_string(scene.objects().size()));
  std::vector<Eigen::Vector3f> labelPoints;
  std::vector<double> labelValues;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const Eigen::Matrix4d pose = objects[i].pose();
    const auto& obj = scene.objects()[i];
    for (std::size_t k = 0; k < obj.points.size(); ++k) {
      labelPoints.push_back(
          (pose.topLeftCorner<3, 3>() * obj.points[k].cast<double>() + pose.topRightCorner<3, 1>())
              .cast<float>());
      labelValues.push_back(obj.graspness[k]);
    }
  }
  if (labelPoints.empty()) throw Error(layout.sceneDir(s), "the scene has no label points");
  const KdTree3 tree(labelPoints);
  const std::vector<int> nearest = tree.nearest(out.points);
  out.values.resize(out.points.size());
  for (std::size_t i = 0; i < nearest.size(); ++i)
    out.values[i] = labelValues[static_cast<std::size_t>(nearest[i])];
  out.constant = !normalizeMinMax(out.values);
  if (out.constant)
    Log::warn(layout.depthPath(s, camera, frame) +
              ": graspness is the same at every point; writing zeros");
  return out;
}

void writeGraspnessFile(const std::string& path, const std::vector<double>& values) {
  writeNpy(path, DType::Float64, {values.size(), 1}, values.data());
}

std::vector<double> readGraspnessFile(const std::string& path) {
  const NpyArray a = readNpy(path);
  const bool ok =
      a.isFloating() && (a.shape.size() == 1 || (a.shape.size() == 2 && a.shape[1] == 1));
  if (!ok) throw Error(path, "graspness array is " + a.describe() + "; expected (N, 1) floats");
  return a.toDouble();
}

}  // namespace graspscope::io

namespace graspscope::io {

namespace {

/// The label-point graspness of the scene used last. It depends on the scene only, and
/// computing it reads every label file of the scene, so frame after frame of one scene (render,
/// the window's frame navigation, report) reuse it instead of paying that pass per frame.
std::shared_ptr<const SceneGraspness> cachedSceneGraspness(const GraspNetLayout& layout, int scene,
                                                           const GraspnessOptions& options) {
  using Key = std::tuple<std::string, int, double, bool, int>;
  static std::mutex mutex;
  static std::optional<Key> key;
  static std::shared_ptr<const SceneGraspness> value;
  const Key k{layout.root(), scene, options.friction, options.sceneCollision,
              static_cast<int>(options.measure)};
  std::lock_guard lock(mutex);
  if (key != k) {
    value = std::make_shared<const SceneGraspness>(layout, scene, options);
    key = k;
  }
  return value;
}

}  // namespace

FrameGraspness loadFrameGraspness(const GraspNetLayout& layout, int scene,
                                  const std::string& camera, int frame,
                                  const GraspnessOptions& options, bool* fromFile) {
  const std::string path = layout.graspnessPath(scene, camera, frame);
  if (fromFile) *fromFile = false;
  if (std::filesystem::exists(path)) {
    FrameGraspness g;
    g.frame = loadDatasetFrame(layout, scene, camera, frame);
    g.frame.mask = graspnetFrameMask(g.frame, cameraToTable(layout, scene, camera, frame), 0.02);
    const BackProjection bp = backProject(g.frame);
    g.values = readGraspnessFile(path);
    if (g.values.size() == bp.cloud.size()) {
      g.pixels = bp.pixelIndex;
      g.points = bp.cloud.positions;
      if (fromFile) *fromFile = true;
      return g;
    }
    Log::warn(path + " has " + std::to_string(g.values.size()) + " rows but the masked cloud " +
              std::to_string(bp.cloud.size()) + " points; recomputing");
  }
  return computeFrameGraspness(layout, *cachedSceneGraspness(layout, scene, options), camera,
                               frame);
}

}  // namespace graspscope::io
