// graspscope: io/dataset/capture_import.h — a user's RGB-D capture written as a GraspNet scene
// camera: rgb/, depth/ (uint16 mm), meta/, workspace_mask/, camK.npy, camera_poses.npy and
// cam0_wrt_table.npy, staged beside the camera folder and published by one rename.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/frame/rgbd_frame.h"
#include "io/dataset/graspnet_layout.h"
#include "io/formats/folder_lock.h"

namespace graspscope::io {

/// A capture's depth image converted to GraspNet's uint16 millimetres.
struct CaptureDepth {
  int width = 0, height = 0;
  std::vector<std::uint16_t> millimetres;  ///< 0 = no reading
  std::size_t outOfRange = 0;              ///< readings beyond 65.535 m (or negative), set to 0
  double medianMetres = 0;                 ///< of the readings, to catch a wrong depth scale
};

/// Reads a depth image in sensor units, `unitsPerMetre` of them to the metre: a single-channel
/// 16-bit PNG, or a (H, W) .npy of unsigned integers or floats (metres with a scale of 1).
/// Values become round(value · 1000 / unitsPerMetre) mm; NaN and 0 are no reading. Throws
/// graspscope::Error naming the file (8-bit or colour PNG, another array shape, no readings).
CaptureDepth readCaptureDepth(const std::string& path, double unitsPerMetre);

/// Writes one camera of a scene from a capture. Frames go into a staging folder beside the
/// camera folder (`.CAMERA.importing`); finish() writes the per-camera files and renames it into
/// place, so the dataset sees the whole camera or nothing. Destroyed unfinished (an error), it
/// removes the staging folder and a scene folder it created. Concurrent imports into one scene
/// take turns (io::FolderLock on the scene folder).
class CaptureSceneWriter {
 public:
  /// Throws graspscope::Error when the camera folder exists already.
  CaptureSceneWriter(const GraspNetLayout& layout, int scene, const std::string& camera);
  ~CaptureSceneWriter();
  CaptureSceneWriter(const CaptureSceneWriter&) = delete;
  CaptureSceneWriter& operator=(const CaptureSceneWriter&) = delete;

  /// rgb/NNNN.png, depth/NNNN.png (frame.depth in mm), meta/NNNN.mat (the intrinsics,
  /// factor_depth 1000, no objects yet) and workspace_mask/NNNN.png.
  void writeFrame(int index, const RgbdFrame& frame, const std::vector<std::uint8_t>& mask);
  /// camK.npy, camera_poses.npy (camera i → camera 0), cam0_wrt_table.npy; then publishes.
  void finish(const PinholeIntrinsics& intrinsics, const std::vector<Eigen::Matrix4d>& cameraPoses,
              const Eigen::Matrix4d& cam0ToTable);
  /// The camera folder as published.
  std::string cameraDir() const { return layout_.cameraDir(scene_, camera_); }

 private:
  std::string staged(const std::string& path) const;
  GraspNetLayout layout_;
  int scene_;
  std::string camera_, staging_;
  bool createdScene_ = false, finished_ = false;
  std::unique_ptr<FolderLock> lock_;
};

}  // namespace graspscope::io
