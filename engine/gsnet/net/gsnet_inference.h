// graspscope: engine/gsnet/net/gsnet_inference.h — GSNet's forward pass from a cloud to grasps
// (reference §6.2–§6.6), and the tensor plumbing it shares with training.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "engine/gsnet/gsnet_api.h"
#include "engine/gsnet/net/gsnet_model.h"

namespace graspscope::gsnet {

/// Runs GSNet on `cloud` (camera frame): samples options.points points (samplePointIndices),
/// voxelises them (0.005 m, floor), encodes, picks FPS seeds among the graspable points (or among
/// all points with options.uniformSeeds), takes each seed's argmax view, groups the seeds in
/// their view's cylinder and decodes one grasp per seed. Sets eval mode and runs without
/// autograd. When no point is graspable, `out` holds the points and the per-point heads but no
/// seeds and no grasps. Fewer than 1024 graspable points give repeated seeds, as the reference.
/// Throws graspscope::Error on an empty cloud.
void predictGsnet(GsnetNet& net, const std::vector<Eigen::Vector3f>& cloud,
                  const InferenceOptions& options, GsnetOutput& out);

/// Everything one forward pass computes for the network's input points, under the reference's
/// end_points names (§6.5) where it has one. Batch size 1; M seeds, N points, C seed channels.
struct GsnetEndPoints {
  QuantizedCloud voxels;  ///< coors (V,4) int32, feats, quantize2original (N,)
  /// (V,C) backbone features per voxel; point i's (seed_features[:, :, i]) is row
  /// quantize2original[i]
  torch::Tensor voxelFeatures;
  torch::Tensor objectness;                 ///< (1,2,N) objectness_score logits
  torch::Tensor graspness;                  ///< (1,N) graspness_score
  std::vector<std::uint8_t> graspableMask;  ///< (N,) graspable_mask
  std::size_t graspableCount = 0;           ///< graspable_count_stage1
  /// fps_idxs (M,): indices into the graspable points in cloud order (with uniformSeeds: into
  /// all points). Empty when nothing is graspable; then the seed fields below stay empty.
  std::vector<int> fpsIndices;
  std::vector<int> seedIndices;             ///< (M,) fps_idxs_in_input: indices into the points
  torch::Tensor seedXyz;                    ///< (1,M,3) xyz_graspable
  torch::Tensor seedFeatures;               ///< (1,C,M) seed_features_graspable (ApproachNet input)
  torch::Tensor viewScore;                  ///< (1,M,V) view_score
  std::vector<int> topViews;                ///< (M,) grasp_top_view_inds
  std::vector<Eigen::Vector3f> topViewXyz;  ///< (M,) grasp_top_view_xyz
  std::vector<Eigen::Matrix3f> topViewRot;  ///< (M,) grasp_top_view_rot
  torch::Tensor resFeatures;                ///< (1,C,M) rotation_res_features
  std::vector<int> cylinderIdx;             ///< (M·16,) cylinder_idx, seed-major
  torch::Tensor cropFeatures;               ///< (1,D,M) crop_group_features (CloudCrop output)
  torch::Tensor graspScore;                 ///< (1,M,12,4) grasp_score_pred
  torch::Tensor graspWidth;                 ///< (1,M,12,4) grasp_width_pred (metres × 10)
  GraspGroup grasps;                        ///< pred_decode, seed order
  /// Milliseconds: voxels, backbone + graspable head, FPS, view head, grouping, crop + SWAD,
  /// decode.
  double msVoxels = 0, msBackbone = 0, msFps = 0, msView = 0, msGroup = 0, msOperation = 0,
         msDecode = 0;
};

/// GSNet's forward pass (eval mode, no autograd) on `points`, the network's input as is (no
/// sampling): voxels, backbone, graspable mask + FPS (or FPS over all points with
/// uniformSeeds), views, cylinder grouping, crop, SWAD and pred_decode.
void forwardGsnet(GsnetNet& net, std::span<const Eigen::Vector3f> points, bool uniformSeeds,
                  GsnetEndPoints& out);

/// Process settings for GSNet on the CPU, applied once (later calls do nothing):
/// - torch intra-op threads from gsnetThreads(0) (benchmarks; entry points scope their own);
/// - OpenBLAS pinned to one thread when the library exports the setter: its own pthread pool
///   fights torch's OpenMP workers (a paper-width forward went from ~1.1 s to ~7 s), and the
///   sparse convolution splits its GEMMs between torch's threads itself;
/// - glibc malloc keeps freed blocks up to 32 MiB in the heap (M_MMAP_THRESHOLD, and
///   M_TRIM_THRESHOLD 256 MiB) instead of unmapping them: a forward allocates and frees
///   tensors of 8–16 MiB, and page-faulting them in afresh cost ~60 ms of the CloudCrop head
///   alone. Skipped when the user sets MALLOC_MMAP_THRESHOLD_ or a malloc mmap_threshold
///   tunable.
/// The plugin calls it before every entry point; benchmarks call it themselves.
void initGsnetRuntime();

/// Threads for one entry point: `threads` if > 0, else GRASPSCOPE_TORCH_THREADS, else the CPUs
/// of the process's affinity mask; 1 in a child forked after the plugin ran (GNU OpenMP's
/// worker pool does not survive fork(): its next parallel region waits forever).
unsigned gsnetThreads(unsigned threads);

/// Sets torch's intra-op threads (and pins OpenBLAS to one) for one entry point and puts the
/// caller's counts back when it ends: a Python process that also uses PyTorch keeps its own.
/// It runs initGsnetRuntime() first.
class TorchThreadScope {
 public:
  explicit TorchThreadScope(unsigned threads);
  ~TorchThreadScope();
  TorchThreadScope(const TorchThreadScope&) = delete;
  TorchThreadScope& operator=(const TorchThreadScope&) = delete;

 private:
  int torch_ = 0, blas_ = 0;
};

/// A contiguous CPU float copy of `t` (any shape), flattened row-major.
std::vector<float> toFloatVector(const torch::Tensor& t);

/// Clouds of equal size as a (B,N,3) float tensor; throws std::invalid_argument when the sizes
/// differ or are zero.
torch::Tensor pointsTensor(const std::vector<std::span<const Eigen::Vector3f>>& clouds);

/// Per-sample rotations as (B,M,3,3) float, row-major R[i][j] (Eigen stores column-major).
torch::Tensor rotationsTensor(const std::vector<std::vector<Eigen::Matrix3f>>& rotations);

/// Per-sample index lists of equal length as a (B, M·…) int64 tensor reshaped to `shape`.
torch::Tensor indexTensor(const std::vector<std::vector<int>>& indices,
                          std::vector<std::int64_t> shape);

/// Seeds of one cloud from the network's per-point heads.
struct ChosenSeeds {
  std::vector<int> indices;        ///< kNumSeeds cloud indices (repeats when short); empty: none
  std::size_t graspable = 0;       ///< points passing graspableMask
  std::vector<int> picks;          ///< the FPS indices behind `indices` (into the candidates)
  std::vector<std::uint8_t> mask;  ///< graspableMask per point
};

/// GSNet's selection: graspableMask on the predicted objectness logits (channel 0 and 1) and
/// graspness, then FPS over the graspable points; with `uniform`, FPS over all points (the
/// paper's Tab. 4 ablation). Empty indices when nothing is graspable (and not uniform).
ChosenSeeds chooseSeeds(std::span<const Eigen::Vector3f> cloud, std::span<const float> obj0,
                        std::span<const float> obj1, std::span<const float> graspness,
                        bool uniform);

/// Seed xyz (B,M,3) and features (B,C,M) gathered at seedIndex (B,M) int64 from points (B,N,3)
/// and features (B,C,N); the gather keeps the autograd graph into the backbone.
std::pair<torch::Tensor, torch::Tensor> gatherSeeds(const torch::Tensor& points,
                                                    const torch::Tensor& features,
                                                    const torch::Tensor& seedIndex);

/// cylinderQuery among each sample's own seeds (GSNet groups the seeds, not the cloud) with
/// those rotations → (B,M,16) int64.
torch::Tensor groupSeeds(const std::vector<std::vector<Eigen::Vector3f>>& seeds,
                         const std::vector<std::vector<Eigen::Matrix3f>>& rotations);

}  // namespace graspscope::gsnet
