// graspscope: tests/engine/eval/force_closure_test.cpp — jaw contacts on a box mesh, the
// friction-cone angles and graspnetAPI's score ladder (reference §4.4, §4.3 step 9).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "engine/eval/force_closure.h"
#include "engine/eval/grasp_evaluation.h"
#include "engine/synth/shapes.h"

namespace graspscope {
namespace {

constexpr double kDeg = M_PI / 180;

RayCaster boxCaster() {
  RayCaster c;
  c.addMesh(makeBox({0.06f, 0.06f, 0.04f}));
  c.commit();
  return c;
}

TEST(ForceClosure, JawsMeetTheFacesTheyCloseOn) {
  const RayCaster box = boxCaster();
  const JawContacts c = closeJaws(box, {0, 0.01, 0}, {1, 0, 0}, 0.08);
  ASSERT_EQ(c.found, 2);
  EXPECT_TRUE(c.p1.isApprox(Eigen::Vector3d(-0.03, 0.01, 0), 1e-6));
  EXPECT_TRUE(c.p2.isApprox(Eigen::Vector3d(0.03, 0.01, 0), 1e-6));
  EXPECT_NEAR(std::abs(c.n1.x()), 1, 1e-6);
  EXPECT_NEAR(std::abs(c.n2.x()), 1, 1e-6);
  double a1 = -1, a2 = -1;
  ASSERT_TRUE(frictionConeAngles(c, a1, a2));
  EXPECT_NEAR(a1, 0, 1e-6);
  EXPECT_NEAR(a2, 0, 1e-6);
  EXPECT_DOUBLE_EQ(graspScore(a1, a2), 0.2);
}

TEST(ForceClosure, ATiltedClosingAxisHasThatAngleAtBothContacts) {
  const RayCaster box = boxCaster();
  const Eigen::Vector3d axis(std::cos(35 * kDeg), std::sin(35 * kDeg), 0);
  const JawContacts c = closeJaws(box, Eigen::Vector3d::Zero(), axis, 0.09);
  ASSERT_EQ(c.found, 2);
  EXPECT_NEAR(c.p1.x(), -0.03, 1e-6);
  EXPECT_NEAR(c.p1.y(), -0.03 * std::tan(35 * kDeg), 1e-6);
  double a1 = 0, a2 = 0;
  ASSERT_TRUE(frictionConeAngles(c, a1, a2));
  EXPECT_NEAR(a1, 35 * kDeg, 1e-5);
  EXPECT_NEAR(a2, 35 * kDeg, 1e-5);
  EXPECT_DOUBLE_EQ(graspScore(a1, a2), 0.8);
}

TEST(ForceClosure, NoContactWhenAJawMissesOrStartsInside) {
  const RayCaster box = boxCaster();
  double a1 = 0, a2 = 0;
  // The jaw line passes 5 cm beside the box.
  const JawContacts beside = closeJaws(box, {0, 0.08, 0}, {1, 0, 0}, 0.08);
  EXPECT_EQ(beside.found, 0);
  EXPECT_FALSE(frictionConeAngles(beside, a1, a2));
  // 5 cm open on a 6 cm box: both jaws start inside and meet nothing within 2.5 cm.
  EXPECT_EQ(closeJaws(box, Eigen::Vector3d::Zero(), {1, 0, 0}, 0.05).found, 0);
  // One jaw only: off-centre so that the −x jaw starts outside, the +x one inside.
  const JawContacts one = closeJaws(box, {-0.02, 0, 0}, {1, 0, 0}, 0.03);
  EXPECT_EQ(one.found, 1);
  EXPECT_TRUE(one.have1);
  EXPECT_FALSE(one.have2);
  EXPECT_FALSE(frictionConeAngles(one, a1, a2));
}

TEST(ForceClosure, ConeTestIsInclusiveAtItsHalfAngle) {
  for (double mu : kEvalFrictions) {
    const double cone = std::atan(mu);
    EXPECT_TRUE(forceClosure(cone, cone, mu)) << mu;
    EXPECT_TRUE(forceClosure(0, cone - 1e-9, mu)) << mu;
    EXPECT_FALSE(forceClosure(cone + 1e-9, 0, mu)) << mu;
    EXPECT_FALSE(forceClosure(0, cone + 1e-9, mu)) << mu;
  }
}

TEST(ForceClosure, ScoreIsTheSmallestFrictionThatStillCloses) {
  EXPECT_DOUBLE_EQ(graspScore(0, 0), 0.2);
  EXPECT_DOUBLE_EQ(graspScore(11 * kDeg, 0), 0.2);          // atan 0.2 = 11.31°
  EXPECT_DOUBLE_EQ(graspScore(12 * kDeg, 0), 0.4);          // atan 0.4 = 21.80°
  EXPECT_DOUBLE_EQ(graspScore(0, 25 * kDeg), 0.6);          // atan 0.6 = 30.96°
  EXPECT_DOUBLE_EQ(graspScore(35 * kDeg, 2 * kDeg), 0.8);   // the worse contact decides
  EXPECT_DOUBLE_EQ(graspScore(40 * kDeg, 40 * kDeg), 1.0);  // atan 0.8 = 38.66°
  EXPECT_DOUBLE_EQ(graspScore(50 * kDeg, 0), 1.2);          // atan 1.2 = 50.19°
  EXPECT_DOUBLE_EQ(graspScore(51 * kDeg, 0), -1);
  EXPECT_DOUBLE_EQ(graspScore(M_PI / 2, M_PI / 2), -1);
}

}  // namespace
}  // namespace graspscope
