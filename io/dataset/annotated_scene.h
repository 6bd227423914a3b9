// graspscope: io/dataset/annotated_scene.h — "write scene": the objects a user posed on a
// captured scene, written as GraspNet-1Billion writes a scene (annotations/NNNN.xml,
// object_id_list.txt, label/NNNN.png, meta/NNNN.mat and the scene's collision labels).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "engine/annotation/posed_scene.h"
#include "engine/annotation/scene_poses.h"
#include "io/dataset/graspnet_layout.h"

namespace graspscope::io {

/// scenes/scene_NNNN/<camera>/pose_annotation.json: annotate-scene's document.
std::string scenePosePath(const GraspNetLayout& layout, int scene, const std::string& camera);

/// A camera of a scene as annotation needs it.
struct SceneCamera {
  int frames = 0;
  std::vector<Eigen::Matrix4d> cameraPoses;  ///< camera f → camera 0
  Eigen::Matrix4d cam0ToTable = Eigen::Matrix4d::Identity();
};
/// Reads the frame count, camera_poses.npy and cam0_wrt_table.npy; throws graspscope::Error
/// naming the file that is missing or does not fit (fewer poses than frames).
SceneCamera readSceneCamera(const GraspNetLayout& layout, int scene, const std::string& camera);

/// What writeAnnotatedScene did.
struct SceneWriteSummary {
  int frames = 0;
  std::size_t objects = 0;
  std::vector<PoseIssue> issues;         ///< flagged poses (written all the same)
  std::vector<std::size_t> labelPixels;  ///< per object, over every frame
  std::vector<std::size_t> conflicts;    ///< per object: mesh in front of the observed depth
  double imageSeconds = 0, collisionSeconds = 0;
  bool collisionLabels = false;
};

/// Writes every frame of the camera from `objects` (poses carried through the camera poses,
/// refinements where a frame has them), then object_id_list.txt and, with `collisionLabels`,
/// collision_label/scene_NNNN/collision_labels.npz (the models' grasp labels must exist).
/// Refuses (graspscope::Error, nothing written) an empty object list, a model missing from
/// models/, and a camera whose annotations/ were not made by annotate-scene (a published scene
/// would lose its own).
SceneWriteSummary writeAnnotatedScene(const GraspNetLayout& layout, int scene,
                                      const std::string& camera,
                                      const std::vector<PosedObject>& objects,
                                      bool collisionLabels = true);

}  // namespace graspscope::io
