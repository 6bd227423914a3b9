// graspscope: io/dataset/gsnet_training_data.h — GSNet's training samples from a GraspNet-layout
// dataset (reference §6.2): 15,000 masked points with graspness and objectness labels, and per
// visible object its pose and a subset of its grasp labels, ready for
// engine/gsnet/training_labels.h.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <list>
#include <memory>
#include <string>
#include <vector>

#include "engine/gsnet/training_labels.h"
#include "io/dataset/graspness_files.h"
#include "io/dataset/graspnet_layout.h"

namespace graspscope::io {

struct GsnetTrainingOptions {
  std::size_t numPoints = 15000;  ///< --num_point
  int minObjectPoints = 50;       ///< an object needs this many sampled points of its label
  int minLabelPoints = 300;       ///< subset size min(max(⌊Np/4⌋, this), Np)
  /// Bytes of scene labels and prepared frames kept in memory; beyond it the least recently
  /// used scenes go first (the current one always stays). One GraspNet scene holds
  /// ~Np·115 KB per object, i.e. gigabytes; a synthetic scene ~100 MB, so a whole synthetic
  /// training set fits and no label or image is decoded twice.
  std::size_t cacheBytes = std::size_t{4} << 30;
  /// When a frame has no graspness file (or one whose rows do not match the masked cloud),
  /// compute it as generate_graspness.py would (§5); false: throw instead.
  bool computeMissingGraspness = true;
  GraspnessOptions graspness;  ///< used only for graspness computed on the fly
};

/// One object of a sample. Scores and widths are row-major (n, 300, 12, 4).
struct GsnetObjectSample {
  int modelId = 0;                                                           ///< 0-based
  Eigen::Matrix<float, 3, 4> pose = Eigen::Matrix<float, 3, 4>::Identity();  ///< after augmentation
  std::vector<int> labelRows;           ///< rows of the label file that were drawn
  std::vector<Eigen::Vector3f> points;  ///< those label points, object frame
  std::vector<float> scores;  ///< μ; scene collision → 0, −1 (no force closure) kept as is
  std::vector<float> widths;  ///< offsets[..., 2], metres
};

struct GsnetSample {
  int scene = 0, frame = 0;
  std::vector<Eigen::Vector3f> points;     ///< camera frame, after augmentation
  std::vector<int> cloudRows;              ///< row of each point in the masked cloud
  std::vector<std::int32_t> pixels;        ///< row-major pixel of each point
  std::vector<float> graspness;            ///< graspness file rows of the points
  std::vector<std::uint8_t> objectness;    ///< label image > 0 at the point's pixel
  std::vector<GsnetObjectSample> objects;  ///< in meta cls_indexes order
  bool mirrored = false;                   ///< x → −x was applied
  double rotationAngle = 0.0;              ///< about the camera x axis, radians (0 unaugmented)
  Eigen::Matrix3f augmentation = Eigen::Matrix3f::Identity();  ///< rotation · mirror

  /// The objects as training_labels.h takes them; the spans point into this sample.
  std::vector<gsnet::ObjectGraspLabels> objectLabels() const;
};

/// GSNet's training set over some scenes of one camera. Samples are (scene, frame) pairs,
/// scene-major. Not thread-safe: give each loader thread its own instance.
///
/// Conventions: scores keep μ = −1 (the score mask of §6.7 step 5 turns every μ ≤ 0 into 0
/// later, and view graspness counts only 0 < μ ≤ 0.6, so −1 and 0 train alike); the label
/// files' own self-collision flags are ignored, as the reference loaders do; arr_i of the
/// collision file is the i-th object of object_id_list.txt (§1.6), looked up by model id, which
/// equals GSNet's cls_indexes position whenever the dataset's orders agree. A mirrored sample's
/// poses have det R = −1, as the reference's: reflected label frames, not rotations.
/// Scene labels and each frame's masked cloud (points, pixels, graspness, label per point) are
/// read once and kept while they fit options.cacheBytes; a budget smaller than the set re-reads
/// them when a shuffled order comes back to an evicted scene.
class GsnetTrainingData {
 public:
  /// Counts the frames of each scene (files in depth/); throws graspscope::Error when a scene
  /// has none.
  GsnetTrainingData(const std::string& datasetRoot, const std::string& camera,
                    std::vector<int> scenes, GsnetTrainingOptions options = {});
  ~GsnetTrainingData();

  std::size_t size() const { return samples_.size(); }
  /// The (scene, frame) of a sample index.
  std::pair<int, int> sceneFrame(std::size_t index) const;

  /// Sample `index`: deterministic for (index, seed); the random draws do not depend on
  /// `augment`, so the augmented sample is exactly the unaugmented one transformed. Throws
  /// graspscope::Error naming the file when a label, collision, graspness or meta file is
  /// missing or has the wrong shape, or when the scene lists no objects.
  GsnetSample sample(std::size_t index, std::uint64_t seed, bool augment);

  /// Bytes of label data held by the scene cache now.
  std::size_t cacheBytes() const;
  const GraspNetLayout& layout() const { return layout_; }

 private:
  struct SceneCache;
  struct FrameData;
  SceneCache& scene(int id);
  /// The frame's masked cloud with its graspness and labels, from the cache or the files.
  const FrameData& frameData(SceneCache& scene, int frame);
  void evictBeyondBudget();

  GraspNetLayout layout_;
  std::string camera_;
  GsnetTrainingOptions options_;
  std::vector<std::pair<int, int>> samples_;
  std::list<std::unique_ptr<SceneCache>> cache_;  ///< most recently used first
};

}  // namespace graspscope::io
