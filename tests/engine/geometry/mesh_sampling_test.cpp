// graspscope: tests/engine/geometry/mesh_sampling_test.cpp
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "engine/core/error.h"
#include "engine/geometry/mesh_sampling.h"
#include "engine/synth/shapes.h"

namespace graspscope {
namespace {

void expectOnMesh(const Mesh& mesh, const std::vector<SurfaceSample>& samples) {
  for (const SurfaceSample& s : samples) {
    ASSERT_GE(s.triangle, 0);
    ASSERT_LT(static_cast<std::size_t>(s.triangle), mesh.size());
    const Eigen::Vector3i& f = mesh.triangles[static_cast<std::size_t>(s.triangle)];
    const Eigen::Vector3f a = mesh.vertices[f[0]], b = mesh.vertices[f[1]], c = mesh.vertices[f[2]];
    ASSERT_NEAR(s.normal.norm(), 1.f, 1e-5f);
    ASSERT_TRUE(s.normal.isApprox(mesh.faceNormal(static_cast<std::size_t>(s.triangle))));
    ASSERT_NEAR((s.point - a).dot(s.normal), 0.f, 1e-7f);
    // Inside the triangle: the three edge cross products agree with the normal.
    for (const auto& [p, q] : {std::pair{a, b}, std::pair{b, c}, std::pair{c, a}})
      ASSERT_GE((q - p).cross(s.point - p).dot(s.normal), -1e-9f);
  }
}

double minPairwiseDistance(const std::vector<SurfaceSample>& samples) {
  double best = INFINITY;
  for (std::size_t i = 0; i < samples.size(); ++i)
    for (std::size_t j = i + 1; j < samples.size(); ++j)
      best = std::min(best,
                      (samples[i].point.cast<double>() - samples[j].point.cast<double>()).norm());
  return best;
}

TEST(MeshSampling, UniformSamplesLieOnTheirTriangles) {
  const Mesh sphere = makeSphere(0.04f);
  SplitMix64 rng(3);
  const auto samples = sampleSurfaceUniform(sphere, 5000, rng);
  ASSERT_EQ(samples.size(), 5000u);
  expectOnMesh(sphere, samples);
  EXPECT_TRUE(sampleSurfaceUniform(sphere, 0, rng).empty());
}

TEST(MeshSampling, UniformChoosesTrianglesByArea) {
  // A 10 × 10 × 1 slab: the two big faces hold 200 / 240 of the area.
  const Mesh slab = makeBox({0.1f, 0.1f, 0.01f});
  SplitMix64 rng(11);
  const auto samples = sampleSurfaceUniform(slab, 20000, rng);
  std::size_t big = 0;
  for (const auto& s : samples)
    big += std::abs(s.normal.z()) > 0.5f;
  EXPECT_NEAR(static_cast<double>(big) / 20000.0, 200.0 / 240.0, 0.01);
}

TEST(MeshSampling, NoAreaOrBadSpacingThrows) {
  Mesh flat;
  flat.vertices = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  flat.triangles = {{0, 1, 2}};
  SplitMix64 rng(1);
  EXPECT_THROW(sampleSurfaceUniform(flat, 1, rng), Error);
  EXPECT_THROW(sampleSurfaceEven(makeBox({0.1f, 0.1f, 0.1f}), 0.f, 1), Error);
  EXPECT_THROW(sampleSurfaceEven(makeBox({0.1f, 0.1f, 0.1f}), -1.f, 1), Error);
  EXPECT_THROW(sampleSurfaceEven(makeBox({1.f, 1.f, 1.f}), 1e-5f, 1), Error);
}

TEST(MeshSampling, EvenSamplesKeepTheirSpacing) {
  const float spacing = 0.008f;
  for (const Mesh& mesh :
       {makeBox({0.1f, 0.08f, 0.06f}), makeSphere(0.04f), makeTorus(0.04f, 0.015f)}) {
    const auto samples = sampleSurfaceEven(mesh, spacing, 5);
    expectOnMesh(mesh, samples);
    EXPECT_GE(minPairwiseDistance(samples), spacing);
    // Greedy thinning of ~10 candidates per spacing² keeps ~0.58 per spacing² (measured
    // 0.56–0.61 on these shapes; random sequential packing would saturate near 0.70).
    const double density =
        static_cast<double>(samples.size()) * spacing * spacing / mesh.surfaceArea();
    EXPECT_GT(density, 0.54);
    EXPECT_LT(density, 0.63);
  }
}

TEST(MeshSampling, EvenSamplesAreDeterministic) {
  const Mesh mesh = makeCylinder(0.03f, 0.1f);
  const auto a = sampleSurfaceEven(mesh, 0.01f, 42), b = sampleSurfaceEven(mesh, 0.01f, 42);
  const auto c = sampleSurfaceEven(mesh, 0.01f, 43);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].point, b[i].point);
    EXPECT_EQ(a[i].triangle, b[i].triangle);
  }
  ASSERT_FALSE(c.empty());
  EXPECT_NE(a.front().point, c.front().point);
}

}  // namespace
}  // namespace graspscope
