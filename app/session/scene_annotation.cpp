// graspscope: app/session/scene_annotation.cpp
#include "app/session/scene_annotation.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>

#include "engine/core/error.h"
#include "engine/frame/depth_normals.h"
#include "engine/geometry/mesh_sampling.h"
#include "io/dataset/dataset_frames.h"
#include "io/dataset/model_names.h"
#include "io/dataset/scene_pose_file.h"
#include "io/formats/mesh_files.h"

namespace graspscope::app {
namespace fs = std::filesystem;

SceneAnnotation::SceneAnnotation(const AnnotateSceneRequest& q) : request_(q), layout_(q.dataset) {
  if (q.dataset.empty()) throw Error("annotate-scene needs a dataset root");
  if (!io::GraspNetLayout::looksLikeDataset(q.dataset))
    throw Error(q.dataset, "is not a dataset root (no scenes/ folder)");
  camera_ = io::readSceneCamera(layout_, q.scene, q.camera);
  const std::string doc = documentPath();
  if (!fs::exists(doc))
    for (int f = 0; f < camera_.frames; ++f)
      if (fs::exists(layout_.annotationPath(q.scene, q.camera, f)))
        throw Error(layout_.annotationPath(q.scene, q.camera, f),
                    "was not written by annotate-scene: this scene's own annotations would be "
                    "replaced; annotate a copy (or an imported capture)");
  poses_.reset(io::readScenePoses(doc), false);
  for (const auto& o : poses_.objects())
    if (!fs::exists(layout_.modelObjPath(o.modelId)))
      throw Error(doc, "poses model " + std::to_string(o.modelId) + ", which " +
                           layout_.modelObjPath(o.modelId) + " does not hold");
  setFrame(0);
}

SceneAnnotation::~SceneAnnotation() = default;

std::string SceneAnnotation::documentPath() const {
  return io::scenePosePath(layout_, request_.scene, request_.camera);
}

void SceneAnnotation::setFrame(int f) {
  if (f < 0 || f >= camera_.frames)
    throw Error("frame " + std::to_string(f) + ": the scene has frames 0-" +
                std::to_string(camera_.frames - 1));
  // With an imported capture's workspace mask: the tool shows (and snaps onto) its table.
  capture_ = io::loadDatasetFrame(layout_, request_.scene, request_.camera, f, true);
  frame_ = f;
  target_.reset();
}

Eigen::Matrix4d SceneAnnotation::cameraToTable() const {
  return camera_.cam0ToTable * camera_.cameraPoses[static_cast<std::size_t>(frame_)];
}

Eigen::Matrix4d SceneAnnotation::pose(std::size_t object) const {
  return poses_.poseIn(object, frame_, camera_.cameraPoses);
}

std::vector<SceneModel> SceneAnnotation::models(const std::string& filter) const {
  std::vector<SceneModel> out;
  std::error_code ec;
  const auto lower = [](std::string s) {
    for (char& c : s)
      c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
  };
  const std::string want = lower(filter);
  for (const auto& e : fs::directory_iterator(layout_.root() + "/models", ec)) {
    const std::string name = e.path().filename().string();
    if (name.size() != 3 || !std::all_of(name.begin(), name.end(), ::isdigit)) continue;
    const int id = std::stoi(name);
    if (!fs::exists(layout_.modelObjPath(id))) continue;
    SceneModel m{id, io::labelName(layout_.root(), id + 1)};
    if (!want.empty() && lower(m.name).find(want) == std::string::npos && name.find(want) != 0)
      continue;
    out.push_back(m);
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.id < b.id; });
  return out;
}

const Mesh& SceneAnnotation::mesh(int id) const {
  auto it = meshes_.find(id);
  if (it != meshes_.end()) return it->second;
  const std::string path = layout_.modelObjPath(id);
  if (!fs::exists(path))
    throw Error(path, "missing: model " + std::to_string(id) +
                          " is not in the dataset (graspscope label-object adds it)");
  return meshes_.emplace(id, io::readObj(path)).first->second;
}

std::string SceneAnnotation::modelName(int id) const {
  return io::labelName(layout_.root(), id + 1);
}

const std::vector<Eigen::Vector3f>& SceneAnnotation::samples(int id, bool normals) const {
  if (!points_.count(id)) {
    auto& p = points_[id];
    auto& n = normals_[id];
    for (const auto& s : sampleSurfaceEven(mesh(id), 0.003f, 1)) {
      p.push_back(s.point);
      n.push_back(s.normal);
    }
  }
  return normals ? normals_.at(id) : points_.at(id);
}

void SceneAnnotation::changed() {
  io::writeScenePoses(documentPath(), poses_.objects());
  poses_.markSaved();
}

std::size_t SceneAnnotation::add(int id, double u, double v) {
  const auto& k = capture_.intrinsics;
  char where[64];
  std::snprintf(where, sizeof where, "pixel (%g, %g)", u, v);
  if (!(u >= 0 && v >= 0 && u < capture_.width && v < capture_.height))
    throw Error(std::string(where) + " is outside the " + std::to_string(capture_.width) + "x" +
                std::to_string(capture_.height) + " image");
  Eigen::Matrix4d toCamera;
  if (!dropOnTable(mesh(id).vertices, Eigen::Matrix3d::Identity(), u, v, k.fx, k.fy, k.cx, k.cy,
                   cameraToTable(), toCamera))
    throw Error(std::string(where) +
                " does not look at the table: drop the object where the table is");
  return addAt(id, toCamera);
}

std::size_t SceneAnnotation::addOnTable(int id, const Eigen::Vector3d& point) {
  const Eigen::Matrix4d toTable = cameraToTable();
  const Eigen::Vector3d inTable =
      toTable.topLeftCorner<3, 3>() * point + toTable.topRightCorner<3, 1>();
  return addAt(id, restOnTable(mesh(id).vertices, Eigen::Matrix3d::Identity(), inTable, toTable));
}

std::size_t SceneAnnotation::addAt(int id, const Eigen::Matrix4d& toCamera) {
  (void)mesh(id);  // refuses a model that is not there
  const Eigen::Matrix4d toCamera0 =
      camera_.cameraPoses[static_cast<std::size_t>(frame_)] * toCamera;
  selected_ = poses_.add(id, toCamera0);
  changed();
  return *selected_;
}

void SceneAnnotation::select(std::size_t object) {
  if (object >= poses_.objects().size())
    throw Error("object " + std::to_string(object) + ": the scene holds " +
                std::to_string(poses_.objects().size()) + " objects");
  selected_ = object;
}

std::size_t SceneAnnotation::requireSelected() const {
  if (!selected_ || *selected_ >= poses_.objects().size())
    throw Error("no object is selected (add one, or select one)");
  return *selected_;
}

void SceneAnnotation::apply(const Eigen::Matrix4d& toCamera, bool merge) {
  const std::size_t i = requireSelected();
  poses_.setPose(i, frame_, toCamera, camera_.cameraPoses, refineFrame_ && frame_ != 0, merge);
  if (!merge) changed();
}

void SceneAnnotation::dragTo(const Eigen::Matrix4d& toCamera) {
  apply(toCamera, dragging_);
  dragging_ = true;
}

void SceneAnnotation::endDrag() {
  if (!dragging_) return;
  dragging_ = false;
  changed();
}

void SceneAnnotation::slide(double dx, double dy) {
  apply(slideOnTable(pose(requireSelected()), cameraToTable(), dx, dy));
}

void SceneAnnotation::turn(double radians) {
  apply(turnAboutTableNormal(pose(requireSelected()), cameraToTable(), radians));
}

void SceneAnnotation::move(const Eigen::Vector3d& rotationVector, const Eigen::Vector3d& shift) {
  apply(moveFreely(pose(requireSelected()), cameraToTable(), rotationVector, shift));
}

void SceneAnnotation::setPose(const Eigen::Matrix4d& toCamera) {
  apply(toCamera);
}

void SceneAnnotation::removeSelected() {
  poses_.remove(requireSelected());
  selected_.reset();
  changed();
}

IcpResult SceneAnnotation::snap(const IcpOptions& options) {
  const std::size_t i = requireSelected();
  const int id = poses_.objects()[i].modelId;
  if (!target_) target_ = std::make_unique<IcpTarget>(depthTarget(capture_));
  const IcpResult r =
      registerPointToPlane(samples(id, false), samples(id, true), *target_, pose(i), options);
  if (r.matches == 0)
    throw Error("snap: no captured points near object " + std::to_string(i) +
                " (move it onto its points first)");
  apply(r.pose);
  return r;
}

bool SceneAnnotation::undo() {
  if (!poses_.undo()) return false;
  if (selected_ && *selected_ >= poses_.objects().size()) selected_.reset();
  changed();
  return true;
}

bool SceneAnnotation::redo() {
  if (!poses_.redo()) return false;
  changed();
  return true;
}

std::vector<PosedMesh> SceneAnnotation::posedMeshes() const {
  std::vector<PosedMesh> out;
  for (std::size_t i = 0; i < poses_.objects().size(); ++i)
    out.push_back({poses_.objects()[i].modelId, &mesh(poses_.objects()[i].modelId), pose(i)});
  return out;
}

PosedSceneImages SceneAnnotation::images() const {
  return renderPosedScene(posedMeshes(), capture_);
}

std::vector<PoseIssue> SceneAnnotation::issues() const {
  return poseIssues(posedMeshes(), cameraToTable());
}

io::SceneWriteSummary SceneAnnotation::writeScene(bool collisionLabels) {
  changed();
  return io::writeAnnotatedScene(layout_, request_.scene, request_.camera, poses_.objects(),
                                 collisionLabels);
}

}  // namespace graspscope::app
