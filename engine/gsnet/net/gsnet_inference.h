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
  std::vector<int> indices;   ///< kNumSeeds cloud indices (repeats when short); empty: none
  std::size_t graspable = 0;  ///< points passing graspableMask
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
