// graspscope: io/dataset/eval_dataset.h — what GraspNet's evaluation reads: a scene's object models
// (sampled points and meshes), each frame's poses and table, and the dump of predictions.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "engine/eval/grasp_evaluation.h"
#include "io/dataset/graspnet_layout.h"

namespace graspscope::io {

/// A scene's models, loaded once (graspnetAPI's get_scene_models) and shared by its frames and
/// threads: models/NNN/nontextured.ply voxel-sampled, and for the contacts models/NNN/
/// textured.sdf (the reference's model) or, where a model has none, textured.obj (rays).
class EvalSceneModels {
 public:
  /// Throws graspscope::Error naming the file that is missing or malformed.
  EvalSceneModels(const GraspNetLayout& layout, int scene, const std::string& camera,
                  const EvalOptions& options);

  /// The frame: objects and poses from its annotation XML, the table grid (1 m × 1 m × 5 cm,
  /// 8 mm) moved into its camera by cam0_wrt_table · camera_poses[frame].
  EvalFrame frame(int frame) const;
  int scene() const { return scene_; }
  const std::vector<int>& modelIds() const { return ids_; }
  /// Model id → the contact model that decides its grasps (contactModelName).
  std::map<int, std::string> contactModels() const;

 private:
  const GraspNetLayout& layout_;
  int scene_;
  std::string camera_;
  std::vector<int> ids_;
  std::map<int, EvalModel> models_;
  std::vector<Eigen::Vector3d> table_;  ///< table frame
};

/// graspnetAPI's create_table_points(1.0, 1.0, 0.05, dx=-0.5, dy=-0.5, dz=-0.05, 0.008) in the
/// table frame: 125 × 125 × 6 points.
std::vector<Eigen::Vector3d> referenceTableGrid();

/// <dump>/scene_XXXX/<camera>/NNNN.npy, the layout graspnet-baseline and GSNet save.
std::string dumpPath(const std::string& dump, int scene, const std::string& camera, int frame);

/// Reads a dump file as a GraspGroup (N × 17, finite, rotations valid); an empty (0, 17) or
/// (0,) array is an empty group. Throws graspscope::Error naming the file otherwise.
GraspGroup readDump(const std::string& path);

}  // namespace graspscope::io
