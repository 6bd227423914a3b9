// graspscope: app/session/scene_annotation.h — `graspscope annotate-scene`: objects from
// models/ posed on a captured scene, for every caller (the window, a script, Python). Each
// change is autosaved (pose_annotation.json, atomically) and can be undone without limit.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/annotation/posed_scene.h"
#include "engine/annotation/scene_poses.h"
#include "engine/frame/rgbd_frame.h"
#include "engine/geometry/icp_registration.h"
#include "io/dataset/annotated_scene.h"

namespace graspscope::app {

struct AnnotateSceneRequest {
  std::string dataset;
  int scene = 0;
  std::string camera = "realsense";
};

/// One model of models/ as the tool lists it.
struct SceneModel {
  int id = 0;
  std::string name;
};

/// The annotation of one scene camera.
class SceneAnnotation {
 public:
  /// Opens the scene (its camera poses, table frame and first frame) and the saved document.
  /// Throws graspscope::Error naming the file when the scene is missing, or when its
  /// annotations/ were not made by annotate-scene (a published scene: work on a copy).
  explicit SceneAnnotation(const AnnotateSceneRequest& request);
  ~SceneAnnotation();

  const AnnotateSceneRequest& request() const { return request_; }
  int frames() const { return camera_.frames; }
  int frame() const { return frame_; }
  void setFrame(int frame);
  const RgbdFrame& capture() const { return capture_; }
  const io::SceneCamera& camera() const { return camera_; }
  /// Camera of the current frame → table.
  Eigen::Matrix4d cameraToTable() const;
  const ScenePoses& poses() const { return poses_; }
  /// Model → camera of the current frame.
  Eigen::Matrix4d pose(std::size_t object) const;

  /// models/ as listed (ids ascending), optionally those whose name or id contains `filter`.
  std::vector<SceneModel> models(const std::string& filter = "") const;
  const Mesh& mesh(int modelId) const;
  /// The name textured.obj's header gives ("box_003"), else "model 003".
  std::string modelName(int modelId) const;

  /// Drops model `modelId` where pixel (u, v) of the current frame meets the table, upright as
  /// its file stores it; selects it. Throws when the model is missing or the ray misses the table.
  std::size_t add(int modelId, double u, double v);
  /// Drops model `modelId` on the table at `point` (the current camera's frame, on the table:
  /// where a view's ray met it), upright as its file stores it; selects it.
  std::size_t addOnTable(int modelId, const Eigen::Vector3d& point);
  /// Adds model `modelId` at `toCamera` (model → camera of the current frame); selects it.
  std::size_t addAt(int modelId, const Eigen::Matrix4d& toCamera);
  void select(std::size_t object);
  std::optional<std::size_t> selected() const { return selected_; }
  /// Edits of the selected object (none selected: an Error), each one undo step.
  void slide(double dx, double dy);
  void turn(double radians);
  void move(const Eigen::Vector3d& rotationVector, const Eigen::Vector3d& shift);
  void setPose(const Eigen::Matrix4d& toCamera);
  /// A mouse drag of the selected object: every pose of one drag is one undo step, and the
  /// document is saved when the drag ends.
  void dragTo(const Eigen::Matrix4d& toCamera);
  void endDrag();
  void removeSelected();
  /// ICP of the selected object onto the current frame's cloud, from its pose; the result is
  /// kept (one undo step) and returned with its fitness and RMSE.
  IcpResult snap(const IcpOptions& options = {});
  /// With refinement on, edits in a frame other than 0 stay in that frame.
  void setRefineFrame(bool on) { refineFrame_ = on; }
  bool refineFrame() const { return refineFrame_; }
  bool undo();
  bool redo();

  /// The posed meshes of the current frame, their label image and depth conflicts.
  std::vector<PosedMesh> posedMeshes() const;
  PosedSceneImages images() const;
  std::vector<PoseIssue> issues() const;
  /// "Write scene" (io::writeAnnotatedScene).
  io::SceneWriteSummary writeScene(bool collisionLabels = true);
  /// The document's path (autosaved after every change).
  std::string documentPath() const;

 private:
  void changed();
  const std::vector<Eigen::Vector3f>& samples(int modelId, bool normals) const;
  std::size_t requireSelected() const;
  void apply(const Eigen::Matrix4d& toCamera, bool merge = false);

  AnnotateSceneRequest request_;
  io::GraspNetLayout layout_;
  io::SceneCamera camera_;
  int frame_ = 0;
  RgbdFrame capture_;
  ScenePoses poses_;
  std::optional<std::size_t> selected_;
  bool refineFrame_ = false, dragging_ = false;
  mutable std::map<int, Mesh> meshes_;
  mutable std::map<int, std::vector<Eigen::Vector3f>> points_, normals_;
  mutable std::unique_ptr<IcpTarget> target_;  ///< of the current frame, made on first snap
};

}  // namespace graspscope::app
