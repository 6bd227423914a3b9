// graspscope: engine/gsnet/input_pipeline.cpp
#include "engine/gsnet/input_pipeline.h"

#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <string>
#include <unordered_map>

#include "engine/core/error.h"

namespace graspscope::gsnet {
namespace {

// Uniform integer in [0, n) from mt19937's 32-bit outputs: reject the top partial block so
// every residue is equally likely. Fixed by the standard engine alone, hence portable.
std::uint32_t uniformBelow(std::mt19937& rng, std::uint32_t n) {
  const std::uint64_t range = std::uint64_t{1} << 32;
  const std::uint64_t limit = range - range % n;
  for (;;) {
    const std::uint64_t r = rng();
    if (r < limit) return static_cast<std::uint32_t>(r % n);
  }
}

struct VoxelKey {
  std::array<std::int32_t, 4> c;
  bool operator==(const VoxelKey& o) const { return c == o.c; }
};

struct VoxelKeyHash {
  std::size_t operator()(const VoxelKey& k) const {
    std::uint64_t h = 1469598103934665603ull;
    for (std::int32_t v : k.c) {
      h ^= static_cast<std::uint32_t>(v);
      h *= 1099511628211ull;
      h ^= h >> 29;
    }
    return static_cast<std::size_t>(h);
  }
};

}  // namespace

std::vector<int> samplePointIndices(std::size_t cloudSize, std::size_t count, std::uint32_t seed) {
  if (count == 0) return {};
  if (cloudSize == 0) throw Error("GSNet point sampling: the cloud is empty");
  if (cloudSize > static_cast<std::size_t>(std::numeric_limits<int>::max()) ||
      count > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw Error("GSNet point sampling: more than 2^31 points");
  std::mt19937 rng(seed);
  std::vector<int> out;
  if (cloudSize >= count) {
    // Partial Fisher–Yates: the first `count` slots of a random permutation.
    std::vector<int> perm(cloudSize);
    std::iota(perm.begin(), perm.end(), 0);
    for (std::size_t i = 0; i < count; ++i) {
      const std::size_t j = i + uniformBelow(rng, static_cast<std::uint32_t>(cloudSize - i));
      std::swap(perm[i], perm[j]);
    }
    perm.resize(count);
    return perm;
  }
  out.resize(cloudSize);
  std::iota(out.begin(), out.end(), 0);
  out.reserve(count);
  for (std::size_t i = cloudSize; i < count; ++i)
    out.push_back(static_cast<int>(uniformBelow(rng, static_cast<std::uint32_t>(cloudSize))));
  return out;
}

std::vector<Eigen::Vector3f> gatherPoints(std::span<const Eigen::Vector3f> cloud,
                                          std::span<const int> indices) {
  std::vector<Eigen::Vector3f> out;
  out.reserve(indices.size());
  for (int i : indices) {
    if (i < 0 || static_cast<std::size_t>(i) >= cloud.size())
      throw Error("GSNet gather: index " + std::to_string(i) + " outside a cloud of " +
                  std::to_string(cloud.size()) + " points");
    out.push_back(cloud[static_cast<std::size_t>(i)]);
  }
  return out;
}

Eigen::Vector3i voxelCoordinate(const Eigen::Vector3f& p, float voxelSize) {
  Eigen::Vector3i v;
  for (int a = 0; a < 3; ++a) {
    const float q = std::floor(p[a] / voxelSize);
    if (!std::isfinite(q) || q < -2147483648.0f || q >= 2147483648.0f)
      throw Error("GSNet voxelisation: coordinate " + std::to_string(p[a]) +
                  " has no int32 voxel index");
    v[a] = static_cast<int>(q);
  }
  return v;
}

SparseVoxels voxelize(std::span<const Eigen::Vector3f> points, float voxelSize) {
  return voxelizeBatch({points}, voxelSize);
}

SparseVoxels voxelizeBatch(const std::vector<std::span<const Eigen::Vector3f>>& clouds,
                           float voxelSize) {
  SparseVoxels out;
  std::size_t total = 0;
  for (const auto& c : clouds)
    total += c.size();
  out.quantize2original.reserve(total);
  std::unordered_map<VoxelKey, int, VoxelKeyHash> rows;
  rows.reserve(total);
  int point = 0;
  for (std::size_t b = 0; b < clouds.size(); ++b) {
    for (const Eigen::Vector3f& p : clouds[b]) {
      const Eigen::Vector3i v = voxelCoordinate(p, voxelSize);
      const VoxelKey key{{static_cast<std::int32_t>(b), v.x(), v.y(), v.z()}};
      const auto [it, inserted] = rows.emplace(key, static_cast<int>(out.coords.size()));
      if (inserted) {
        out.coords.push_back(key.c);
        out.representative.push_back(point);
      }
      out.quantize2original.push_back(it->second);
      ++point;
    }
  }
  return out;
}

}  // namespace graspscope::gsnet
