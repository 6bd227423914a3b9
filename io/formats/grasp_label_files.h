// graspscope: io/formats/grasp_label_files.h — grasp_label/NNN_labels.npz and
// collision_label/scene_XXXX/collision_labels.npz (reference §1.5–1.6), written and read per
// batch of points so that hundreds of MB never sit in memory at once.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "io/formats/npy_stream.h"

namespace graspscope::io {

/// Grasps per label point: 300 views × 12 angles × 4 depths.
inline constexpr std::size_t kLabelGraspsPerPoint = 300 * 12 * 4;

/// Writes an object's grasp labels: points (Np, 3) float32, offsets (Np, 300, 12, 4, 3)
/// float32, collision (Np, 300, 12, 4) bool, scores (Np, 300, 12, 4) float32. Batches go to
/// temporary .npy files beside the target; finish() packs them into the .npz atomically.
class GraspLabelWriter {
 public:
  GraspLabelWriter(const std::string& path, const std::vector<Eigen::Vector3f>& points);
  ~GraspLabelWriter();
  /// Appends the labels of the next points (kLabelGraspsPerPoint entries per point).
  void append(std::size_t points, const float* offsets, const std::uint8_t* collision,
              const float* scores);
  void finish();

 private:
  std::string path_, tmpDir_;
  std::unique_ptr<NpyFileWriter> offsets_, collision_, scores_;
  bool finished_ = false;
};

/// Reads an object's grasp labels point batch by point batch.
class GraspLabelReader {
 public:
  explicit GraspLabelReader(const std::string& path);
  const std::vector<Eigen::Vector3f>& points() const { return points_; }
  /// The next `count` points' offsets (3 per grasp), scores and (when the file has it) the
  /// object self-collision flags; false once every point has been read.
  bool next(std::size_t count, std::vector<float>& offsets, std::vector<float>& scores,
            std::vector<std::uint8_t>& collision);
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::vector<Eigen::Vector3f> points_;
  std::unique_ptr<NpzMemberStream> offsets_, scores_, collision_;
};

/// Writes a scene's collision labels: arr_i (Np_i, 300, 12, 4) bool per object of
/// object_id_list.txt, streamed like GraspLabelWriter.
class CollisionLabelWriter {
 public:
  explicit CollisionLabelWriter(const std::string& path);
  ~CollisionLabelWriter();
  /// Starts arr_<index> with `points` points.
  void beginObject(std::size_t index, std::size_t points);
  void append(std::size_t points, const std::uint8_t* collision);
  void finish();

 private:
  std::string path_, tmpDir_;
  std::unique_ptr<NpyFileWriter> current_;
  std::vector<std::pair<std::string, std::string>> members_;
  bool finished_ = false;
};

}  // namespace graspscope::io
