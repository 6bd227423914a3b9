// graspscope: engine/annotation/scene_poses.h — the objects a user poses on a captured scene,
// with unlimited undo/redo (the state of `graspscope annotate-scene`).
//
// Poses live in the first camera's frame (camera 0), as one placement serves every frame of a
// sequence: frame f sees object→camera_f = camera_poses[f]⁻¹ · object→camera_0. A frame may hold
// its own refinement of an object, which then wins for that frame. No files here
// (io/annotation/scene_pose_file keeps the document on disk).
#pragma once

#include <Eigen/Core>
#include <map>
#include <vector>

namespace graspscope {

/// One object placed in the scene.
struct PosedObject {
  int modelId = 0;                                          ///< models/NNN
  Eigen::Matrix4d toCamera0 = Eigen::Matrix4d::Identity();  ///< model → camera 0
  std::map<int, Eigen::Matrix4d> refined;                   ///< frame → model → that camera
  friend bool operator==(const PosedObject&, const PosedObject&) = default;
};

/// The placed objects and their history. Every change is one undo step.
class ScenePoses {
 public:
  const std::vector<PosedObject>& objects() const { return objects_; }
  /// Adds an object; returns its index.
  std::size_t add(int modelId, const Eigen::Matrix4d& toCamera0);
  /// Sets an object's pose (model → camera of `frame`) in a sequence with `cameraPoses`
  /// (camera f → camera 0): the shared pose, carried to every frame without a refinement of
  /// its own; with `refineOnly`, a refinement for this frame alone.
  /// With `merge`, the change joins the previous undo step (the moves of one mouse drag).
  void setPose(std::size_t object, int frame, const Eigen::Matrix4d& toCamera,
               const std::vector<Eigen::Matrix4d>& cameraPoses, bool refineOnly = false,
               bool merge = false);
  /// Drops a frame's refinement of an object (it follows the shared pose again).
  void clearRefinement(std::size_t object, int frame);
  void remove(std::size_t object);
  /// Replaces everything (a loaded document); one undo step unless `keepHistory` is false.
  void reset(std::vector<PosedObject> objects, bool keepHistory = true);

  bool undo();
  bool redo();
  bool canUndo() const { return !undo_.empty(); }
  bool canRedo() const { return !redo_.empty(); }
  /// Changes since the document was last saved (markSaved).
  bool dirty() const { return revision_ != savedRevision_; }
  void markSaved() { savedRevision_ = revision_; }

  /// Object → camera of frame `frame`: its refinement there, else the shared pose carried by
  /// the camera poses.
  Eigen::Matrix4d poseIn(std::size_t object, int frame,
                         const std::vector<Eigen::Matrix4d>& cameraPoses) const;

 private:
  void commit();
  std::vector<PosedObject> objects_;
  std::vector<std::vector<PosedObject>> undo_, redo_;
  long revision_ = 0, savedRevision_ = 0;
};

/// Where an object dropped at pixel (u, v) lands: the ray through the pixel meets the table
/// plane (z = 0 of `cameraToTable`); the model keeps `rotationInTable` and is lifted so that its
/// lowest vertex touches the table. Returns model → camera, or nothing when the ray misses the
/// table (parallel to it, or meeting it behind the camera).
bool dropOnTable(const std::vector<Eigen::Vector3f>& modelVertices,
                 const Eigen::Matrix3d& rotationInTable, double u, double v, double fx, double fy,
                 double cx, double cy, const Eigen::Matrix4d& cameraToTable,
                 Eigen::Matrix4d& toCamera);

/// The model resting on the table at `tablePoint` (table frame; its z is ignored) with
/// `rotationInTable`, its lowest vertex on the table. Returns model → camera.
Eigen::Matrix4d restOnTable(const std::vector<Eigen::Vector3f>& modelVertices,
                            const Eigen::Matrix3d& rotationInTable,
                            const Eigen::Vector3d& tablePoint,
                            const Eigen::Matrix4d& cameraToTable);

/// The constrained drags of the pose tool, all about the object's origin and in the table frame:
/// a slide on the plane, a turn about the plane's normal, and a free move (any twist).
Eigen::Matrix4d slideOnTable(const Eigen::Matrix4d& toCamera, const Eigen::Matrix4d& cameraToTable,
                             double dx, double dy);
Eigen::Matrix4d turnAboutTableNormal(const Eigen::Matrix4d& toCamera,
                                     const Eigen::Matrix4d& cameraToTable, double radians);
Eigen::Matrix4d moveFreely(const Eigen::Matrix4d& toCamera, const Eigen::Matrix4d& cameraToTable,
                           const Eigen::Vector3d& rotationVector, const Eigen::Vector3d& shift);

}  // namespace graspscope
