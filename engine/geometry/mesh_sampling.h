// graspscope: engine/geometry/mesh_sampling.h — points on a mesh surface, uniform or evenly
// spaced, with the outward normal of the triangle each lies on.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "engine/core/random.h"
#include "engine/geometry/mesh.h"

namespace graspscope {

/// A point on a mesh surface.
struct SurfaceSample {
  Eigen::Vector3f point = Eigen::Vector3f::Zero();
  Eigen::Vector3f normal = Eigen::Vector3f::Zero();  ///< the triangle's unit outward normal
  int triangle = -1;                                 ///< index into Mesh::triangles
};

/// `n` independent samples, uniform over the surface: triangles chosen in proportion to their
/// area, then a uniform point inside. Degenerate triangles are never chosen. Throws
/// graspscope::Error when n > 0 and the mesh has no area.
std::vector<SurfaceSample> sampleSurfaceUniform(const Mesh& mesh, std::size_t n, SplitMix64& rng);

/// Nearly even samples (Poisson-disk-like): no two are closer than `spacing` (Euclidean, in 3D),
/// and the surface is covered without large holes. Made by drawing about 10 uniform candidates
/// per spacing² of area and keeping, in drawing order, each one that is at least `spacing` from
/// all kept so far. About 0.58 · area / spacing² samples come back (measured 0.56–0.61 on
/// boxes, spheres, cylinders and tori; tests/engine/geometry/mesh_sampling_test.cpp). The same seed
/// gives the same samples. Throws graspscope::Error for spacing <= 0, a mesh without area, or a
/// spacing so small that more than 20 million candidates would be needed.
std::vector<SurfaceSample> sampleSurfaceEven(const Mesh& mesh, float spacing, std::uint64_t seed);

}  // namespace graspscope
