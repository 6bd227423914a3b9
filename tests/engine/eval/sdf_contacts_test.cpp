// graspscope: tests/engine/eval/sdf_contacts_test.cpp — the reference contact model (dex-net's jaw
// march, dexnetCloseFingers + dexnetGraspScore) on grids from buildSdf, against friction
// coefficients worked out by hand. Score thresholds, atan μ in degrees: 0.2 → 11.31,
// 0.4 → 21.80, 0.6 → 30.96, 0.8 → 38.66, 1.0 → 45, 1.2 → 50.19; above 50.19° the score is −1.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "engine/eval/dexnet_contacts.h"
#include "engine/geometry/sdf_builder.h"
#include "engine/synth/shapes.h"

namespace graspscope {
namespace {

constexpr double kDeg = M_PI / 180;

struct Shape {
  std::shared_ptr<const SdfGrid> grid;
  DexnetSdf sdf;
  explicit Shape(const Mesh& m) : grid(std::make_shared<const SdfGrid>(buildSdf(m))), sdf(grid) {}
  DexnetClosing close(const Eigen::Vector3d& c, const Eigen::Vector3d& axis, double w) const {
    return dexnetCloseFingers(sdf, c, axis.normalized(), w);
  }
  double score(const Eigen::Vector3d& c, const Eigen::Vector3d& axis, double w) const {
    return dexnetGraspScore(close(c, axis, w));
  }
};

Eigen::Vector3d inXy(double deg) {
  return {std::cos(deg * kDeg), std::sin(deg * kDeg), 0};
}

TEST(SdfContacts, BoxFaceGraspsScoreByTheirAngleToTheFaceNormal) {
  // Box 4 × 8 × 6 cm. The jaw axis in the xy plane at θ to the x faces' normal, through the
  // centre: both contacts lie on the faces x = ±2 cm (|y| = 2 tan θ cm < 4 cm, away from the
  // edges), their normals are ±x, and the line joining them is the jaw axis itself, so
  // α1 = α2 = θ. Width 0.07 m starts both jaws outside (2 / cos 48° = 3.0 cm < 3.5 cm).
  const Shape box(makeBox({0.04f, 0.08f, 0.06f}));
  const struct {
    double deg, score;
  } cases[] = {{0, 0.2}, {10, 0.2}, {17, 0.4}, {25, 0.6}, {35, 0.8}, {40, 1.0}, {48, 1.2}};
  for (const auto& c : cases) {
    const Eigen::Vector3d centre(0.001, -0.002, 0.004);  // off the grid's symmetry planes
    const DexnetClosing closing = box.close(centre, inXy(c.deg), 0.07);
    ASSERT_TRUE(closing.contacts) << c.deg << "°";
    EXPECT_NEAR(closing.alpha1 / kDeg, c.deg, 0.3) << c.deg << "°";
    EXPECT_NEAR(closing.alpha2 / kDeg, c.deg, 0.3) << c.deg << "°";
    EXPECT_NEAR(std::fabs(closing.jaws[0].point.x()), 0.02, 0.1 * box.grid->resolution);
    EXPECT_DOUBLE_EQ(dexnetGraspScore(closing), c.score) << c.deg << "°";
  }
  // 55°: the x-face contacts sit at |y| = 2.86 cm, still on the faces; 55° > 50.19°: −1.
  EXPECT_DOUBLE_EQ(box.score({0, 0, 0}, inXy(55), 0.09), -1.0);
}

TEST(SdfContacts, BoxGraspsThatMissOrStartInsideScoreMinusOne) {
  const Shape box(makeBox({0.04f, 0.08f, 0.06f}));
  // Jaws 1.5 cm from the centre start inside the 4 cm wide box: no surface ahead of them.
  EXPECT_DOUBLE_EQ(box.score({0, 0, 0}, Eigen::Vector3d::UnitX(), 0.03), -1.0);
  // Centre 1 cm beyond the y = 4 cm face, closing along x: both jaws pass beside the box.
  EXPECT_DOUBLE_EQ(box.score({0, 0.05, 0}, Eigen::Vector3d::UnitX(), 0.06), -1.0);
}

TEST(SdfContacts, SphereChordAtDistanceDFromTheCentreNeedsAsinDOverR) {
  // Sphere of radius R = 3 cm, jaws along x on the line at height d: the contacts are at
  // x = ±√(R² − d²), the normals radial, each at α = asin(d/R) to the chord. dex-net's normal
  // is a plane fit to the on-surface points among 26 fixed stencil directions, so on a curved
  // surface it snaps to a few directions (at dim 100 here α reads 0, 7.6, 16.9, 24.7, 33.4,
  // 40.0 / 42.8, 45, 47.6, 50.0, 56.6°): up to ~5° off. Each d is chosen so that the true α and
  // the snapped one fall into the same score band, clear of its thresholds.
  const double R = 0.03;
  const Shape sphere(makeSphere(static_cast<float>(R), {192, 96}));
  const struct {
    double alphaDeg, score;
  } cases[] = {{0, 0.2},  {4, 0.2},    {14, 0.4}, {23, 0.6},
               {34, 0.8}, {42.5, 1.0}, {47, 1.2}, {55, -1.0}};
  for (const auto& c : cases) {
    const double d = R * std::sin(c.alphaDeg * kDeg);
    const DexnetClosing closing = sphere.close({0.0003, 0.0002, d}, Eigen::Vector3d::UnitX(), 0.08);
    ASSERT_TRUE(closing.contacts) << c.alphaDeg << "°";
    EXPECT_NEAR(closing.alpha1 / kDeg, c.alphaDeg, 5.0) << "α = " << c.alphaDeg << "°";
    EXPECT_NEAR(closing.alpha2 / kDeg, c.alphaDeg, 5.0) << "α = " << c.alphaDeg << "°";
    EXPECT_DOUBLE_EQ(dexnetGraspScore(closing), c.score) << "α = " << c.alphaDeg << "°";
  }
}

TEST(SdfContacts, TorusAcrossItsTubeIsAntipodalAndItsHoleHoldsNothing) {
  // Torus: centre circle radius 4 cm, tube radius 1 cm. Any jaw axis in the tube's cross-section
  // plane through the centre circle is a diameter of the tube: radial normals along the line,
  // α = 0 (the stencil's snapping leaves a few degrees), score 0.2. Closing in the hole (centre
  // of the torus) meets no material: −1.
  const Shape torus(makeTorus(0.04f, 0.01f, {192, 64}));
  const Eigen::Vector3d onCircle(0.04 * std::cos(0.3), 0.04 * std::sin(0.3), 0);
  const Eigen::Vector3d radial(std::cos(0.3), std::sin(0.3), 0);
  for (double tiltDeg : {0.0, 45.0, 90.0}) {
    const Eigen::Vector3d axis =
        std::cos(tiltDeg * kDeg) * radial + std::sin(tiltDeg * kDeg) * Eigen::Vector3d::UnitZ();
    const DexnetClosing closing = torus.close(onCircle, axis, 0.035);
    ASSERT_TRUE(closing.contacts) << tiltDeg;
    EXPECT_LT(std::max(closing.alpha1, closing.alpha2) / kDeg, 8.0) << tiltDeg;
    EXPECT_DOUBLE_EQ(dexnetGraspScore(closing), 0.2) << "tilt " << tiltDeg << "°";
  }
  EXPECT_DOUBLE_EQ(torus.score({0, 0, 0}, Eigen::Vector3d::UnitX(), 0.05), -1.0);
}

TEST(SdfContacts, AnExactDistanceFieldYieldsNoContactOnAFlatFace) {
  // Why buildSdf jitters its values: without it the field is linear along a face-normal jaw
  // line and dex-net's parabola fit is rejected as flat (spec §5, §9).
  SdfBuildOptions exact;
  exact.perturbation = 0;
  const auto grid =
      std::make_shared<const SdfGrid>(buildSdf(makeBox({0.04f, 0.08f, 0.06f}), exact));
  const DexnetClosing c =
      dexnetCloseFingers(DexnetSdf(grid), {0.001, -0.002, 0.004}, Eigen::Vector3d::UnitX(), 0.07);
  EXPECT_FALSE(c.contacts);
  EXPECT_DOUBLE_EQ(dexnetGraspScore(c), -1.0);
}

}  // namespace
}  // namespace graspscope
