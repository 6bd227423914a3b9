// graspscope: engine/gsnet/input_pipeline.h — GSNet's point sampling and sparse voxelisation
// (reference §6.2 steps 2–4).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "engine/gsnet/gsnet_constants.h"

namespace graspscope::gsnet {

/// Indices of `count` points drawn from a cloud of `cloudSize` points, as GSNet's dataset does:
/// when cloudSize ≥ count, `count` distinct indices without replacement (in random order, like
/// numpy.random.choice); otherwise every index 0..cloudSize−1 in order followed by the
/// shortfall drawn with replacement. The draws come from std::mt19937(seed) through a
/// rejection-sampled bounded draw of our own (std::uniform_int_distribution is
/// implementation-defined), so one seed gives one result on every platform. It does not
/// reproduce NumPy's random stream. Throws graspscope::Error when count > 0 and the cloud is
/// empty.
std::vector<int> samplePointIndices(std::size_t cloudSize, std::size_t count = kNumInputPoints,
                                    std::uint32_t seed = 0);

/// The rows of `cloud` at `indices`.
std::vector<Eigen::Vector3f> gatherPoints(std::span<const Eigen::Vector3f> cloud,
                                          std::span<const int> indices);

/// Voxel coordinate of one point: floor(p / voxelSize) per axis, the division in float32 like
/// GSNet's `coors = xyz / voxel_size` and the floor as MinkowskiEngine's sparse_collate does
/// (−0.001 → −1, not 0).
Eigen::Vector3i voxelCoordinate(const Eigen::Vector3f& p, float voxelSize = kVoxelSize);

/// MinkowskiEngine's sparse_collate + sparse_quantize(return_index, return_inverse) for a batch.
struct SparseVoxels {
  /// Unique voxels as (batch, x, y, z) int32 rows. Order: first occurrence in the
  /// batch-concatenated point order. ME's order comes from its hash map and is unspecified;
  /// nothing downstream depends on it as long as quantize2original agrees with it.
  std::vector<std::array<std::int32_t, 4>> coords;
  /// For every input point (batch-concatenated), the row of its voxel in `coords`.
  std::vector<int> quantize2original;
  /// For every voxel, the input point (batch-concatenated index) that represents it: the first
  /// point that fell into it. GSNet's features are all ones, so which point is immaterial.
  std::vector<int> representative;
};

/// Voxelises one cloud (batch index 0).
SparseVoxels voxelize(std::span<const Eigen::Vector3f> points, float voxelSize = kVoxelSize);

/// Voxelises a batch: cloud b gets batch index b; point indices run over the concatenation.
/// Throws graspscope::Error on a non-finite coordinate or one whose voxel index overflows int32.
SparseVoxels voxelizeBatch(const std::vector<std::span<const Eigen::Vector3f>>& clouds,
                           float voxelSize = kVoxelSize);

}  // namespace graspscope::gsnet
