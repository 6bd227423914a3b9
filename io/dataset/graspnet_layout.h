// graspscope: io/dataset/graspnet_layout.h — where GraspNet-1Billion keeps each file (reference
// §1.1), and the small per-scene files (object ids, camera poses, intrinsics).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "engine/camera/pinhole.h"

namespace graspscope::io {

/// Paths in a dataset root laid out like GraspNet-1Billion. Pure path arithmetic: nothing is
/// checked until a file is read.
class GraspNetLayout {
 public:
  explicit GraspNetLayout(std::string root) : root_(std::move(root)) {}
  const std::string& root() const { return root_; }

  std::string sceneDir(int scene) const;                              ///< scenes/scene_XXXX
  std::string cameraDir(int scene, const std::string& camera) const;  ///< .../kinect
  std::string rgbPath(int scene, const std::string& camera, int frame) const;
  std::string depthPath(int scene, const std::string& camera, int frame) const;
  std::string labelPath(int scene, const std::string& camera, int frame) const;
  std::string metaPath(int scene, const std::string& camera, int frame) const;
  std::string annotationPath(int scene, const std::string& camera, int frame) const;
  /// .../workspace_mask/NNNN.png: not in the published dataset; `import-capture` writes one
  /// per frame of a user's capture (its table and what stands on it).
  std::string workspaceMaskPath(int scene, const std::string& camera, int frame) const;
  std::string cameraPosesPath(int scene, const std::string& camera) const;
  std::string cam0WrtTablePath(int scene, const std::string& camera) const;
  std::string camKPath(int scene, const std::string& camera) const;
  std::string objectIdListPath(int scene) const;
  std::string rsWrtKnPath(int scene) const;
  std::string modelDir(int model) const;  ///< models/NNN
  std::string modelPlyPath(int model) const;
  std::string modelObjPath(int model) const;
  std::string modelSdfPath(int model) const;    ///< models/NNN/textured.sdf (dex-net's SDF)
  std::string graspLabelPath(int model) const;  ///< grasp_label/NNN_labels.npz
  std::string collisionLabelPath(
      int scene) const;  ///< collision_label/scene_XXXX/collision_labels.npz
  std::string graspnessPath(int scene, const std::string& camera, int frame) const;

  /// Scene ids present under scenes/, ascending.
  std::vector<int> scenes() const;
  /// Number of frames of a camera (files in its depth/ folder).
  int frameCount(int scene, const std::string& camera) const;
  /// True when `root` has a scenes/ folder.
  static bool looksLikeDataset(const std::string& root);

 private:
  std::string root_;
};

/// The two GraspNet cameras.
inline const std::vector<std::string>& graspNetCameras() {
  static const std::vector<std::string> cameras = {"kinect", "realsense"};
  return cameras;
}
/// Nominal intrinsics of a GraspNet camera by name; throws graspscope::Error for other names.
PinholeIntrinsics graspNetIntrinsics(const std::string& camera);

/// object_id_list.txt: one 0-based model id per line.
std::vector<int> readObjectIdList(const std::string& path);
void writeObjectIdList(const std::string& path, const std::vector<int>& ids);

/// An (N, 4, 4) or (4, 4) float .npy as transforms; throws unless the shape fits.
std::vector<Eigen::Matrix4d> readTransforms(const std::string& path);
Eigen::Matrix4d readTransform(const std::string& path);
void writeTransforms(const std::string& path, const std::vector<Eigen::Matrix4d>& transforms);
void writeTransform(const std::string& path, const Eigen::Matrix4d& transform);
/// camK.npy: a 3×3 intrinsic matrix.
PinholeIntrinsics readCamK(const std::string& path, int width, int height);
void writeCamK(const std::string& path, const PinholeIntrinsics& k);

}  // namespace graspscope::io
