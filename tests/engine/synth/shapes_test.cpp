// graspscope: tests/engine/synth/shapes_test.cpp
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "engine/core/error.h"
#include "engine/synth/shapes.h"

namespace graspscope {
namespace {

constexpr double kPi = 3.14159265358979323846;

void expectClosedWithVolume(const Mesh& mesh, double expected, double relTol) {
  EXPECT_TRUE(isWatertight(mesh));
  EXPECT_GT(mesh.volume(), 0);
  EXPECT_NEAR(mesh.volume(), expected, relTol * expected);
  for (std::size_t t = 0; t < mesh.size(); ++t)
    ASSERT_GT(mesh.faceArea(t), 0) << "triangle " << t;
}

/// Distance from p to the polyline.
double distanceToPath(const Eigen::Vector3f& p, const std::vector<Eigen::Vector3f>& path) {
  double best = INFINITY;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Eigen::Vector3d a = path[i].cast<double>(), b = path[i + 1].cast<double>();
    const Eigen::Vector3d q = p.cast<double>();
    const double s = std::clamp((q - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    best = std::min(best, (a + s * (b - a) - q).norm());
  }
  return best;
}

TEST(Shapes, BoxIsClosedWithExactVolume) {
  const Mesh box = makeBox({0.04f, 0.06f, 0.1f});
  EXPECT_EQ(box.vertices.size(), 8u);
  EXPECT_EQ(box.size(), 12u);
  expectClosedWithVolume(box, 0.04 * 0.06 * 0.1, 1e-6);
  EXPECT_TRUE(box.bounds().center().isZero(1e-7f));
  EXPECT_TRUE(box.bounds().extent().isApprox(Eigen::Vector3f(0.04f, 0.06f, 0.1f)));
}

TEST(Shapes, CurvedPrimitivesMatchAnalyticVolumes) {
  const double r = 0.03, h = 0.08;
  expectClosedWithVolume(makeCylinder(0.03f, 0.08f), kPi * r * r * h, 0.01);
  expectClosedWithVolume(makeSphere(0.03f), 4.0 / 3 * kPi * r * r * r, 0.01);
  expectClosedWithVolume(makeCone(0.03f, 0.08f), kPi * r * r * h / 3, 0.01);
  expectClosedWithVolume(makeCapsule(0.03f, 0.08f), kPi * r * r * h + 4.0 / 3 * kPi * r * r * r,
                         0.01);
  expectClosedWithVolume(makeTorus(0.05f, 0.015f), 2 * kPi * kPi * 0.05 * 0.015 * 0.015, 0.02);
}

TEST(Shapes, CurvedPrimitivesAreCentredWithTheRequestedSize) {
  EXPECT_TRUE(makeCylinder(0.03f, 0.08f)
                  .bounds()
                  .extent()
                  .isApprox(Eigen::Vector3f(0.06f, 0.06f, 0.08f), 1e-3f));
  EXPECT_TRUE(makeCapsule(0.02f, 0.05f)
                  .bounds()
                  .extent()
                  .isApprox(Eigen::Vector3f(0.04f, 0.04f, 0.09f), 1e-3f));
  const Aabb cone = makeCone(0.03f, 0.08f).bounds();
  EXPECT_FLOAT_EQ(cone.min.z(), -0.04f);
  EXPECT_FLOAT_EQ(cone.max.z(), 0.04f);
  const Aabb sphere = makeSphere(0.05f).bounds();
  EXPECT_FLOAT_EQ(sphere.min.z(), -0.05f);
  EXPECT_FLOAT_EQ(sphere.max.z(), 0.05f);
}

TEST(Shapes, SpherePolesAreSingleVertices) {
  const Tessellation t{12, 8};
  const Mesh sphere = makeSphere(1.f, t);
  // Two poles plus (rings − 1) latitude rings of `segments` vertices, no seam duplicates.
  EXPECT_EQ(sphere.vertices.size(), 2u + 7u * 12u);
  EXPECT_TRUE(isWatertight(sphere));
}

TEST(Shapes, CoarseTessellationsStayClosed) {
  for (const Tessellation t : {Tessellation{3, 2}, Tessellation{4, 3}, Tessellation{7, 5}}) {
    EXPECT_TRUE(isWatertight(makeSphere(0.02f, t)));
    EXPECT_TRUE(isWatertight(makeCylinder(0.02f, 0.05f, t)));
    EXPECT_TRUE(isWatertight(makeCapsule(0.02f, 0.05f, t)));
    EXPECT_TRUE(isWatertight(makeCone(0.02f, 0.05f, t)));
    EXPECT_TRUE(isWatertight(makeTorus(0.04f, 0.01f, t)));
    EXPECT_TRUE(isWatertight(makeTube({{0, 0, 0}, {0.05f, 0, 0}, {0.05f, 0.05f, 0}}, 0.01f, t)));
  }
}

TEST(Shapes, LatheWithPoleAndCapMatchesFrustumVolume) {
  // A frustum from r = 0.04 at z = 0 to r = 0.02 at z = 0.05, closed by flat caps, then a cone
  // on top ending on the axis.
  const Mesh m = makeLathe({{0.04f, 0.f}, {0.02f, 0.05f}, {0.f, 0.08f}});
  const double frustum = kPi * 0.05 / 3 * (0.04 * 0.04 + 0.04 * 0.02 + 0.02 * 0.02);
  const double cone = kPi * 0.02 * 0.02 * 0.03 / 3;
  expectClosedWithVolume(m, frustum + cone, 0.01);
  EXPECT_FLOAT_EQ(m.bounds().min.z(), 0.f);  // not re-centred
}

TEST(Shapes, PrismsAreClosedWithExactVolume) {
  const Mesh wedge = makePrism({{0.f, 0.f}, {0.1f, 0.f}, {0.f, 0.05f}}, 0.04f);
  EXPECT_EQ(wedge.vertices.size(), 6u);
  EXPECT_EQ(wedge.size(), 8u);
  expectClosedWithVolume(wedge, 0.5 * 0.1 * 0.05 * 0.04, 1e-5);
  EXPECT_FLOAT_EQ(wedge.bounds().min.z(), -0.02f);
  EXPECT_FLOAT_EQ(wedge.bounds().max.z(), 0.02f);
  // An L is not convex, but its outer corner sees all of it.
  const Mesh l = makePrism(
      {{0.f, 0.f}, {0.1f, 0.f}, {0.1f, 0.02f}, {0.02f, 0.02f}, {0.02f, 0.06f}, {0.f, 0.06f}},
      0.03f);
  expectClosedWithVolume(l, (0.1 * 0.02 + 0.02 * 0.04) * 0.03, 1e-5);
  std::vector<Eigen::Vector2f> hexagon;
  for (int k = 0; k < 6; ++k)
    hexagon.emplace_back(std::cos(kPi / 3 * k), std::sin(kPi / 3 * k));
  expectClosedWithVolume(makePrism(hexagon, 0.5f), 1.5 * std::sqrt(3.0) * 0.5, 1e-5);
}

TEST(Shapes, EllipsoidIsAScaledSphere) {
  const Mesh e = makeEllipsoid({0.05f, 0.03f, 0.015f});
  expectClosedWithVolume(e, 4.0 / 3 * kPi * 0.05 * 0.03 * 0.015, 0.01);
  EXPECT_TRUE(e.bounds().extent().isApprox(Eigen::Vector3f(0.1f, 0.06f, 0.03f), 1e-3f));
  EXPECT_TRUE(e.bounds().center().isZero(1e-7f));
}

TEST(Shapes, BadArgumentsThrow) {
  EXPECT_THROW(makeBox({0.f, 1.f, 1.f}), Error);
  EXPECT_THROW(makeSphere(-1.f), Error);
  EXPECT_THROW(makeSphere(1.f, Tessellation{2, 8}), Error);
  EXPECT_THROW(makeTorus(0.01f, 0.02f), Error);
  EXPECT_THROW(makeLathe({{0.01f, 0.f}}), Error);
  EXPECT_THROW(makeLathe({{0.01f, 0.f}, {0.f, 0.01f}, {0.01f, 0.02f}}), Error);
  EXPECT_THROW(makeLathe({{0.01f, 0.f}, {0.01f, 0.f}}), Error);
  EXPECT_THROW(makeLathe({{0.f, 0.f}, {0.f, 1.f}}), Error);
  EXPECT_THROW(makeTube({{0, 0, 0}}, 0.01f), Error);
  EXPECT_THROW(makeTube({{0, 0, 0}, {0, 0, 0}}, 0.01f), Error);
  EXPECT_THROW(makeTube({{0, 0, 0}, {1, 0, 0}, {0, 0, 0}}, 0.01f), Error);
  EXPECT_THROW(makePrism({{0.f, 0.f}, {1.f, 0.f}}, 1.f), Error);
  EXPECT_THROW(makePrism({{0.f, 0.f}, {0.f, 1.f}, {1.f, 0.f}}, 1.f), Error);  // clockwise
  EXPECT_THROW(makePrism({{0.f, 0.f}, {1.f, 0.f}, {0.f, 1.f}}, 0.f), Error);
  // The L from the end of a leg, which does not see the far side of the other leg.
  EXPECT_THROW(
      makePrism({{2.f, 0.f}, {2.f, 1.f}, {1.f, 1.f}, {1.f, 2.f}, {0.f, 2.f}, {0.f, 0.f}}, 1.f),
      Error);
  EXPECT_THROW(makeEllipsoid({0.01f, 0.f, 0.01f}), Error);
}

TEST(Shapes, StraightTubeIsACapsule) {
  const float r = 0.01f, len = 0.1f;
  const Mesh tube = makeTube({{0, 0, 0}, {0.03f, 0.02f, 0.01f}}, r);
  const double l = Eigen::Vector3d(0.03, 0.02, 0.01).norm();
  expectClosedWithVolume(tube, kPi * r * r * l + 4.0 / 3 * kPi * r * r * r, 0.01);
  expectClosedWithVolume(makeTube({{0, 0, 0}, {0, 0, len / 2}, {0, 0, len}}, r),
                         kPi * r * r * len + 4.0 / 3 * kPi * r * r * r, 0.01);
}

TEST(Shapes, BentTubeStaysOnItsPathAndClosed) {
  std::vector<Eigen::Vector3f> helix;
  for (int k = 0; k <= 40; ++k) {
    const float a = 0.1f * static_cast<float>(k);
    helix.emplace_back(0.05f * std::cos(a), 0.05f * std::sin(a), 0.004f * a);
  }
  const float r = 0.008f;
  const Mesh tube = makeTube(helix, r);
  EXPECT_TRUE(isWatertight(tube));
  EXPECT_GT(tube.volume(), 0);
  double length = 0;
  for (std::size_t i = 0; i + 1 < helix.size(); ++i)
    length += (helix[i + 1] - helix[i]).norm();
  EXPECT_NEAR(tube.volume(), kPi * r * r * length + 4.0 / 3 * kPi * r * r * r,
              0.02 * tube.volume());
  // Cap and mitre vertices lie on the swept cylinders: at least r from the path, and at most
  // r / cos(bend / 2), reached by the mitre's outer corner just past a joint.
  double maxBend = 0;
  for (std::size_t i = 1; i + 1 < helix.size(); ++i) {
    const Eigen::Vector3f in = (helix[i] - helix[i - 1]).normalized();
    const Eigen::Vector3f out = (helix[i + 1] - helix[i]).normalized();
    maxBend = std::max(maxBend, std::acos(static_cast<double>(in.dot(out))));
  }
  for (const auto& v : tube.vertices) {
    const double d = distanceToPath(v, helix);
    ASSERT_GE(d, r * (1 - 1e-4));
    ASSERT_LE(d, r / std::cos(0.5 * maxBend) * (1 + 1e-4));
  }
}

TEST(Shapes, PlanarTubeDoesNotTwist) {
  // Along a path in the xy plane, parallel transport only rotates frames about z, so ring
  // vertex j has the same height on every ring. A twisting frame would spread the heights.
  std::vector<Eigen::Vector3f> zigzag;
  for (int k = 0; k <= 30; ++k)
    zigzag.emplace_back(0.01f * static_cast<float>(k), k % 2 ? 0.004f : 0.f, 0.f);
  for (int k = 0; k <= 20; ++k) {
    const float a = 0.15f * static_cast<float>(k);
    zigzag.emplace_back(0.3f + 0.05f * std::sin(a), 0.05f * (1 - std::cos(a)), 0.f);
  }
  const Tessellation t{16, 8};
  const Mesh tube = makeTube(zigzag, 0.01f, t);
  ASSERT_TRUE(isWatertight(tube));
  std::set<long> heights;
  for (const auto& v : tube.vertices)
    heights.insert(std::lround(v.z() * 1e6));
  // Path rings: at most 16 heights; each of the 2·3 cap rings and the poles add their own.
  EXPECT_LE(heights.size(), 16u * 7u + 2u);
}

}  // namespace
}  // namespace graspscope
