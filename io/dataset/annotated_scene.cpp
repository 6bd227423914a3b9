// graspscope: io/dataset/annotated_scene.cpp
#include "io/dataset/annotated_scene.h"

#include <Eigen/Geometry>
#include <chrono>
#include <filesystem>

#include "engine/core/error.h"
#include "engine/core/progress.h"
#include "engine/geometry/mesh_sampling.h"
#include "engine/synth/grasp_labeler.h"
#include "io/dataset/dataset_frames.h"
#include "io/dataset/model_names.h"
#include "io/dataset/object_labels.h"
#include "io/dataset/scene_collision_labels.h"
#include "io/formats/annotation_xml.h"
#include "io/formats/grasp_files.h"
#include "io/formats/mesh_files.h"
#include "io/formats/png_io.h"

namespace graspscope::io {
namespace fs = std::filesystem;

std::string scenePosePath(const GraspNetLayout& layout, int scene, const std::string& camera) {
  return layout.cameraDir(scene, camera) + "/pose_annotation.json";
}

SceneCamera readSceneCamera(const GraspNetLayout& layout, int scene, const std::string& camera) {
  if (!fs::is_directory(layout.cameraDir(scene, camera)))
    throw Error(layout.cameraDir(scene, camera),
                "no such scene/camera (import a capture there with graspscope import-capture)");
  SceneCamera c;
  c.frames = layout.frameCount(scene, camera);
  if (c.frames < 1) throw Error(layout.cameraDir(scene, camera), "has no frames in depth/");
  const std::string posesPath = layout.cameraPosesPath(scene, camera);
  c.cameraPoses = readTransforms(posesPath);
  if (static_cast<int>(c.cameraPoses.size()) < c.frames)
    throw Error(posesPath, "holds " + std::to_string(c.cameraPoses.size()) + " camera poses for " +
                               std::to_string(c.frames) + " frames");
  c.cam0ToTable = readTransform(layout.cam0WrtTablePath(scene, camera));
  return c;
}

SceneWriteSummary writeAnnotatedScene(const GraspNetLayout& layout, int scene,
                                      const std::string& camera,
                                      const std::vector<PosedObject>& objects,
                                      bool collisionLabels) {
  if (objects.empty()) throw Error("write scene: no objects are posed yet");
  const SceneCamera cam = readSceneCamera(layout, scene, camera);
  if (!fs::exists(scenePosePath(layout, scene, camera)))
    for (int f = 0; f < cam.frames; ++f)
      if (fs::exists(layout.annotationPath(scene, camera, f)))
        throw Error(layout.annotationPath(scene, camera, f),
                    "was not written by annotate-scene (no pose_annotation.json beside it): "
                    "writing the scene would replace these annotations; work on a copy");
  // Every model's files first: nothing is written unless all of them are there.
  std::vector<Mesh> meshes;
  for (const auto& o : objects) {
    const std::string obj = layout.modelObjPath(o.modelId);
    if (!fs::exists(obj))
      throw Error(obj, "missing: model " + std::to_string(o.modelId) +
                           " is not in the dataset (graspscope label-object adds it)");
    if (collisionLabels && !fs::exists(layout.graspLabelPath(o.modelId)))
      throw Error(layout.graspLabelPath(o.modelId),
                  "missing: the collision labels need model " + std::to_string(o.modelId) +
                      "'s grasp labels (graspscope label-object writes them)");
    meshes.push_back(readObj(obj));
  }
  SceneWriteSummary s;
  s.frames = cam.frames;
  s.objects = objects.size();
  s.labelPixels.assign(objects.size(), 0);
  s.conflicts.assign(objects.size(), 0);
  ScenePoses poses;
  poses.reset(objects, false);
  const auto t0 = std::chrono::steady_clock::now();
  Progress progress("scene " + std::to_string(scene) + " frames written", cam.frames);
  for (int f = 0; f < cam.frames; ++f) {
    const RgbdFrame frame = loadDatasetFrame(layout, scene, camera, f);
    std::vector<PosedMesh> posed;
    for (std::size_t i = 0; i < objects.size(); ++i)
      posed.push_back({objects[i].modelId, &meshes[i], poses.poseIn(i, f, cam.cameraPoses)});
    if (f == 0) s.issues = poseIssues(posed, cam.cam0ToTable);
    const PosedSceneImages images = renderPosedScene(posed, frame);
    for (std::size_t i = 0; i < objects.size(); ++i) {
      s.labelPixels[i] += images.explained[i];
      s.conflicts[i] += images.conflicts[i];
    }
    writePngGray8(layout.labelPath(scene, camera, f), frame.width, frame.height, images.label);
    std::vector<int> cls;
    std::vector<Eigen::Matrix<double, 3, 4>> metaPoses;
    std::vector<AnnotatedObject> xml;
    for (const auto& p : posed) {
      cls.push_back(p.modelId + 1);
      metaPoses.push_back(p.toCamera.topRows<3>());
      AnnotatedObject a;
      a.objId = p.modelId;
      a.name = labelName(layout.root(), p.modelId + 1);
      a.path =
          "models/" + fs::path(layout.modelDir(p.modelId)).filename().string() + "/textured.obj";
      a.position = p.toCamera.topRightCorner<3, 1>();
      a.orientation = Eigen::Quaterniond(Eigen::Matrix3d(p.toCamera.topLeftCorner<3, 3>()));
      xml.push_back(a);
    }
    writeMeta(layout.metaPath(scene, camera, f), frame.intrinsics, frame.factorDepth, cls,
              metaPoses);
    writeAnnotations(layout.annotationPath(scene, camera, f), xml);
    progress.advance();
  }
  progress.finish();
  std::vector<int> ids;
  for (const auto& o : objects)
    ids.push_back(o.modelId);
  writeObjectIdList(layout.objectIdListPath(scene), ids);
  const auto t1 = std::chrono::steady_clock::now();
  s.imageSeconds = std::chrono::duration<double>(t1 - t0).count();
  if (collisionLabels) {
    const ObjectLabelOptions defaults;
    std::vector<CollisionSceneObject> posedInTable;
    for (std::size_t i = 0; i < objects.size(); ++i) {
      const Eigen::Matrix4d toTable = cam.cam0ToTable * objects[i].toCamera0;
      std::vector<Eigen::Vector3f> pts;
      for (const auto& x : sampleSurfaceEven(meshes[i], defaults.labels.collisionPointSpacing,
                                             defaults.collisionPointSeed))
        pts.push_back((toTable.topLeftCorner<3, 3>() * x.point.cast<double>() +
                       toTable.topRightCorner<3, 1>())
                          .cast<float>());
      posedInTable.push_back({objects[i].modelId, toTable, std::move(pts)});
    }
    writeSceneCollisionLabels(layout, scene, posedInTable, defaultGripperSpec().evaluation,
                              defaultGripperSpec().maxWidth);
    s.collisionLabels = true;
  }
  s.collisionSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  return s;
}

}  // namespace graspscope::io
