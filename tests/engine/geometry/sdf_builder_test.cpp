// graspscope: tests/engine/geometry/sdf_builder_test.cpp — buildSdf's grid layout, signs and
// distances against shapes whose signed distance is known in closed form.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <functional>
#include <string>

#include "engine/core/error.h"
#include "engine/geometry/sdf_builder.h"
#include "engine/synth/object_library.h"
#include "engine/synth/shapes.h"
#include "io/formats/mesh_files.h"
#include "io/formats/sdf_file.h"
#include "tests/support/test_paths.h"

namespace graspscope {
namespace {

using Analytic = std::function<double(const Eigen::Vector3d&)>;

Eigen::Vector3d cellPoint(const SdfGrid& g, int i, int j, int k) {
  return g.origin + g.resolution * Eigen::Vector3d(i, j, k);
}

double boxDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& half) {
  const Eigen::Vector3d q = p.cwiseAbs() - half;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

// Every cell: the sign is the analytic one wherever the surface is more than `signBand` away,
// and |value − analytic| ≤ tolerance. Returns the largest error seen.
double compareAll(const SdfGrid& g, const Analytic& f, double tolerance, double signBand) {
  double worst = 0;
  int wrongSign = 0, tooFar = 0;
  for (int k = 0; k < g.dims.z(); ++k)
    for (int j = 0; j < g.dims.y(); ++j)
      for (int i = 0; i < g.dims.x(); ++i) {
        const double want = f(cellPoint(g, i, j, k)), have = g.at(i, j, k);
        if (std::fabs(want) > signBand && (want < 0) != (have < 0)) ++wrongSign;
        worst = std::max(worst, std::fabs(have - want));
        tooFar += std::fabs(have - want) > tolerance;
      }
  EXPECT_EQ(wrongSign, 0) << "cells signed wrongly";
  EXPECT_EQ(tooFar, 0) << "cells off by more than " << tolerance << " m (worst " << worst << ")";
  return worst;
}

TEST(SdfLayout, LongestAxisHasDimSamplesAndTheOthersAreCentred) {
  const Mesh box = makeBox({0.04f, 0.08f, 0.06f});  // longest along y
  const SdfGrid g = sdfLayout(box);
  const double res = 0.08 / 89;                // dim 100, padding 5: 89 cells across the object
  EXPECT_NEAR(g.resolution, res, 1e-7 * res);  // the vertices are float
  EXPECT_EQ(g.dims, Eigen::Vector3i(56, 100, 78));   // ceil(0.04/res)+11 = 56, ceil(0.06/res)+11
  EXPECT_NEAR(g.origin.y(), -0.04 - 5 * res, 1e-9);  // [min − 5 res, max + 5 res] exactly
  EXPECT_NEAR(g.origin.y() + res * 99, 0.04 + 5 * res, 1e-9);
  EXPECT_DOUBLE_EQ(g.origin.x(), -g.resolution * 55 / 2);  // centred on the bbox centre
  EXPECT_DOUBLE_EQ(g.origin.z(), -g.resolution * 77 / 2);
  // A cube keeps dim samples on every axis (no rounding up of an equal extent).
  EXPECT_EQ(sdfLayout(makeBox({0.05f, 0.05f, 0.05f})).dims, Eigen::Vector3i(100, 100, 100));
  SdfBuildOptions o;
  o.dim = 40;
  o.padding = 3;
  EXPECT_EQ(sdfLayout(box, o).dims.y(), 40);
}

TEST(SdfLayout, RejectsBadOptionsAndEmptyMeshes) {
  const Mesh box = makeBox({0.04f, 0.08f, 0.06f});
  SdfBuildOptions o;
  o.padding = -1;
  EXPECT_THROW(sdfLayout(box, o), Error);
  o.padding = 5;
  o.dim = 12;  // < 2·5 + 3
  EXPECT_THROW(sdfLayout(box, o), Error);
  o.dim = 1001;
  EXPECT_THROW(sdfLayout(box, o), Error);
  EXPECT_THROW(sdfLayout(Mesh{}), Error);
  Mesh point;
  point.vertices = {Eigen::Vector3f::Zero(), Eigen::Vector3f::Zero(), Eigen::Vector3f::Zero()};
  point.triangles = {{0, 1, 2}};
  EXPECT_THROW(sdfLayout(point), Error);
}

TEST(BuildSdf, BoxDistancesAreExactAndSignsHoldOnGridAlignedFaces) {
  // A cube's faces all lie exactly on grid rows and columns (x_5 and x_94 on every axis), so
  // many +x rays run along faces and through edges and vertices: the sign must still be right
  // at every cell off the surface, and the distance exact up to the 1 % jitter.
  const Mesh cube = makeBox({0.05f, 0.05f, 0.05f});
  const SdfGrid g = buildSdf(cube);
  ASSERT_EQ(g.dims, Eigen::Vector3i(100, 100, 100));
  const Eigen::Vector3d half = Eigen::Vector3d::Constant(0.025);
  const double jitter = 0.01 * g.resolution;
  compareAll(
      g, [&](const Eigen::Vector3d& p) { return boxDistance(p, half); }, jitter + 1e-7, 1e-7);
  EXPECT_LT(g.at(50, 50, 50), -0.024);  // the centre cell sits ~half a side inside
  EXPECT_GT(g.at(0, 0, 0), 0.0);
  // A box whose faces fall between samples, off-centre in the grid's frame.
  const Mesh box = makeBox({0.04f, 0.08f, 0.06f});
  const SdfGrid h = buildSdf(box);
  compareAll(
      h,
      [&](const Eigen::Vector3d& p) { return boxDistance(p, Eigen::Vector3d(0.02, 0.04, 0.03)); },
      0.01 * h.resolution + 1e-7, 1e-7);
}

TEST(BuildSdf, PerturbationIsBoundedDeterministicAndCanBeTurnedOff) {
  const Mesh box = makeBox({0.03f, 0.02f, 0.025f});
  SdfBuildOptions exact;
  exact.dim = 40;
  exact.perturbation = 0;
  SdfBuildOptions jittered = exact;
  jittered.perturbation = 0.01;
  const SdfGrid a = buildSdf(box, exact), b = buildSdf(box, jittered), c = buildSdf(box, jittered);
  EXPECT_EQ(b.values, c.values);  // bit for bit, whatever the thread timing
  double largest = 0, mean = 0;
  for (std::size_t i = 0; i < a.values.size(); ++i) {
    const double d = (b.values[i] - a.values[i]) / a.resolution;
    largest = std::max(largest, std::fabs(d));
    mean += d;
  }
  EXPECT_LE(largest, 0.01 + 1e-7 / a.resolution);  // the jitter, plus the 0.1 µm rounding
  EXPECT_GT(largest, 0.009);                       // it is there, uniform over [−1, 1] cells·1 %
  EXPECT_LT(std::fabs(mean / a.values.size()), 0.001);
}

TEST(BuildSdf, SphereAndTorusMatchTheirClosedForms) {
  const double R = 0.03;
  const SdfGrid s = buildSdf(makeSphere(static_cast<float>(R), {192, 96}));
  // Tessellation: the chords sit at most R(1 − cos(π/96)) ≈ 16 µm inside the sphere.
  compareAll(
      s, [&](const Eigen::Vector3d& p) { return p.norm() - R; }, 3e-5, s.resolution);
  EXPECT_NEAR(s.at(s.dims.x() / 2, s.dims.y() / 2, s.dims.z() / 2), -R, s.resolution);

  const double a = 0.04, b = 0.01;  // centre-circle radius, tube radius
  const SdfGrid t = buildSdf(makeTorus(static_cast<float>(a), static_cast<float>(b), {192, 64}));
  const Analytic torus = [&](const Eigen::Vector3d& p) {
    return std::hypot(std::hypot(p.x(), p.y()) - a, p.z()) - b;
  };
  compareAll(t, torus, 6e-5, t.resolution);
  // The hole and the middle are outside; the tube's centre circle is inside.
  EXPECT_GT(t.at(t.dims.x() / 2, t.dims.y() / 2, t.dims.z() / 2), 0.025);
}

TEST(BuildSdf, OverlappingComponentsAreOneSolid) {
  // Two closed boxes that overlap (like a mug's handle buried in its body): cells inside both
  // have winding number 2 and are inside; the buried faces do not flip any sign.
  Mesh m = makeBox({0.06f, 0.02f, 0.02f});
  Mesh other = makeBox({0.02f, 0.06f, 0.02f});
  other.transform(Eigen::Matrix3f::Identity(), Eigen::Vector3f(0.01f, 0.005f, 0.003f));
  m.append(other);
  const SdfGrid g = buildSdf(m);
  const Analytic unionDistance = [](const Eigen::Vector3d& p) {
    return std::min(boxDistance(p, {0.03, 0.01, 0.01}),
                    boxDistance(p - Eigen::Vector3d(0.01, 0.005, 0.003), {0.01, 0.03, 0.01}));
  };
  int wrong = 0;
  for (int k = 0; k < g.dims.z(); ++k)
    for (int j = 0; j < g.dims.y(); ++j)
      for (int i = 0; i < g.dims.x(); ++i) {
        const double want = unionDistance(cellPoint(g, i, j, k));
        if (std::fabs(want) > 1e-6 && (want < 0) != (g.at(i, j, k) < 0)) ++wrong;
        if (want > 0) EXPECT_NEAR(g.at(i, j, k), want, 0.01 * g.resolution + 1e-7);
      }
  EXPECT_EQ(wrong, 0);
}

// The generalised winding number of a closed mesh at p: the triangles' solid angles (Van
// Oosterom–Strackee) over 4π. About 1 inside one component, 2 where two overlap, 0 outside;
// independent of any ray.
double windingNumber(const Mesh& m, const Eigen::Vector3d& p) {
  double sum = 0;
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d a = m.vertices[t[0]].cast<double>() - p,
                          b = m.vertices[t[1]].cast<double>() - p,
                          c = m.vertices[t[2]].cast<double>() - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double num = a.dot(b.cross(c));
    const double den = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
    sum += 2 * std::atan2(num, den);
  }
  return sum / (4 * M_PI);
}

TEST(BuildSdf, EveryLibraryKindIsSignedByItsWindingNumber) {
  // Mug, bottle, banana and hammer are unions of overlapping closed parts, and a bowl's wall
  // curls around its open inside; the ray crossings must sign every cell as the solid-angle
  // winding number does (checked on a sparse lattice of cells more than a cell away from the
  // surface).
  for (const auto& m : makeObjectLibrary(kShapeKindCount, 1)) {
    SdfBuildOptions o;
    o.dim = 48;
    const SdfGrid g = buildSdf(m.mesh, o);
    int checked = 0, inside = 0, wrong = 0;
    for (int k = 1; k < g.dims.z(); k += 4)
      for (int j = 2; j < g.dims.y(); j += 4)
        for (int i = 3; i < g.dims.x(); i += 4) {
          if (std::fabs(g.at(i, j, k)) < g.resolution) continue;
          const bool in = windingNumber(m.mesh, cellPoint(g, i, j, k)) > 0.5;
          wrong += in != (g.at(i, j, k) < 0);
          inside += in;
          ++checked;
        }
    EXPECT_EQ(wrong, 0) << m.name << ": " << wrong << " of " << checked << " cells";
    EXPECT_GT(inside, 5) << m.name;
    // The boundary is `padding` cells clear of the object on the longest axis at least.
    double smallest = 1e9;
    for (int k = 0; k < g.dims.z(); ++k)
      for (int j = 0; j < g.dims.y(); ++j)
        for (int i = 0; i < g.dims.x(); ++i)
          if (i == 0 || j == 0 || k == 0 || i == g.dims.x() - 1 || j == g.dims.y() - 1 ||
              k == g.dims.z() - 1)
            smallest = std::min(smallest, g.at(i, j, k));
    EXPECT_GT(smallest, 4.9 * g.resolution) << m.name;
  }
}

TEST(BuildSdf, AgreesWithTheReferenceFixtureSdf) {
  // The eval_parity fixture's textured.sdf comes from an independent generator (64³, padding 4).
  // Sampled at its cells (trilinear on our grid), ours must give the same sign wherever the
  // surface is clear, and the same distance within a fraction of a cell.
  GRASPSCOPE_REQUIRE_FIXTURES();
  const auto dir = test::fixturesDir() / "eval_parity" / "dataset" / "models" / "000";
  const SdfGrid ref = io::readSdf((dir / "textured.sdf").string());
  const SdfGrid ours = buildSdf(io::readObj((dir / "textured.obj").string()));
  int compared = 0, wrongSign = 0;
  double worst = 0;
  for (int k = 0; k < ref.dims.z(); ++k)
    for (int j = 0; j < ref.dims.y(); ++j)
      for (int i = 0; i < ref.dims.x(); ++i) {
        const Eigen::Vector3d g = (cellPoint(ref, i, j, k) - ours.origin) / ours.resolution;
        if ((g.array() < 0).any() || (g.array() >= (ours.dims.cast<double>().array() - 1)).any())
          continue;
        const Eigen::Vector3i f = g.array().floor().cast<int>();
        const Eigen::Vector3d t = g - f.cast<double>();
        double v = 0;
        for (int c = 0; c < 8; ++c) {
          const int dx = c & 1, dy = (c >> 1) & 1, dz = (c >> 2) & 1;
          v += (dx ? t.x() : 1 - t.x()) * (dy ? t.y() : 1 - t.y()) * (dz ? t.z() : 1 - t.z()) *
               ours.at(f.x() + dx, f.y() + dy, f.z() + dz);
        }
        const double want = ref.at(i, j, k);
        ++compared;
        if (std::fabs(want) > 2 * ref.resolution && (want < 0) != (v < 0)) ++wrongSign;
        worst = std::max(worst, std::fabs(v - want));
      }
  EXPECT_GT(compared, 50000);
  EXPECT_EQ(wrongSign, 0);
  EXPECT_LT(worst, 0.5 * ref.resolution) << "largest difference " << worst << " m";
}

}  // namespace
}  // namespace graspscope
