// graspscope: engine/geometry/mesh_sampling.cpp
#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "engine/core/error.h"
#include "engine/geometry/mesh_sampling.h"

namespace graspscope {
namespace {

constexpr double kCandidatesPerSpacing2 = 10.0;
constexpr double kMaxCandidates = 2e7;

std::uint64_t cellKey(const Eigen::Vector3i& c) {
  // 21 bits per axis; distant cells that collide only cost extra distance checks.
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.x()) & 0x1fffff) << 42) |
         (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.y()) & 0x1fffff) << 21) |
         (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.z()) & 0x1fffff));
}

}  // namespace

std::vector<SurfaceSample> sampleSurfaceUniform(const Mesh& mesh, std::size_t n, SplitMix64& rng) {
  if (n == 0) return {};
  std::vector<double> cumulative(mesh.triangles.size());
  double total = 0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    total += mesh.faceArea(t);
    cumulative[t] = total;
  }
  if (!(total > 0)) throw Error("sampleSurfaceUniform: the mesh has no surface area");
  std::vector<SurfaceSample> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double pick = rng.uniform() * total;
    // First triangle whose running area exceeds the pick: zero-area triangles add no width.
    const auto it = std::upper_bound(cumulative.begin(), cumulative.end(), pick);
    const std::size_t t = std::min<std::size_t>(static_cast<std::size_t>(it - cumulative.begin()),
                                                cumulative.size() - 1);
    const float r1 = static_cast<float>(rng.uniform()), r2 = static_cast<float>(rng.uniform());
    // sqrt warps the first coordinate so the point density is uniform over the triangle.
    const float s = std::sqrt(r1);
    const Eigen::Vector3i& f = mesh.triangles[t];
    SurfaceSample sample;
    sample.point = (1 - s) * mesh.vertices[f[0]] + s * (1 - r2) * mesh.vertices[f[1]] +
                   s * r2 * mesh.vertices[f[2]];
    sample.normal = mesh.faceNormal(t);
    sample.triangle = static_cast<int>(t);
    out.push_back(sample);
  }
  return out;
}

std::vector<SurfaceSample> sampleSurfaceEven(const Mesh& mesh, float spacing, std::uint64_t seed) {
  if (!(spacing > 0) || !std::isfinite(spacing))
    throw Error("sampleSurfaceEven: spacing must be positive and finite");
  const double area = mesh.surfaceArea();
  if (!(area > 0)) throw Error("sampleSurfaceEven: the mesh has no surface area");
  const double s = spacing;
  const double wanted = std::ceil(kCandidatesPerSpacing2 * area / (s * s));
  if (wanted > kMaxCandidates)
    throw Error(
        "sampleSurfaceEven: spacing is too small for this mesh (over 20 million "
        "candidates)");
  SplitMix64 rng(seed);
  const std::vector<SurfaceSample> candidates =
      sampleSurfaceUniform(mesh, static_cast<std::size_t>(wanted), rng);

  // Cells as wide as the spacing: every kept point within `spacing` is in the 27 around.
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> grid;
  std::vector<SurfaceSample> kept;
  const double s2 = s * s;
  for (const SurfaceSample& c : candidates) {
    const Eigen::Vector3d p = c.point.cast<double>();
    const Eigen::Vector3i cell(static_cast<int>(std::floor(p.x() / s)),
                               static_cast<int>(std::floor(p.y() / s)),
                               static_cast<int>(std::floor(p.z() / s)));
    bool free = true;
    for (int dx = -1; dx <= 1 && free; ++dx)
      for (int dy = -1; dy <= 1 && free; ++dy)
        for (int dz = -1; dz <= 1 && free; ++dz) {
          const auto it = grid.find(cellKey(cell + Eigen::Vector3i(dx, dy, dz)));
          if (it == grid.end()) continue;
          for (const std::uint32_t k : it->second)
            if ((kept[k].point.cast<double>() - p).squaredNorm() < s2) {
              free = false;
              break;
            }
        }
    if (!free) continue;
    grid[cellKey(cell)].push_back(static_cast<std::uint32_t>(kept.size()));
    kept.push_back(c);
  }
  return kept;
}

}  // namespace graspscope
