// graspscope: tests/engine/interaction/picking_test.cpp
#include "engine/interaction/picking.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "engine/core/error.h"
#include "engine/core/random.h"

namespace graspscope {
namespace {

// graspnetAPI's plot_gripper_pro_max dimensions.
DrawingGripper drawingGripper() {
  return {0.004, 0.004, 0.04, 0.02};
}

ViewSpec orbitingView() {
  ViewSpec v;
  v.eye = {0.4, -1.1, 0.9};
  v.target = {0, 0, 0.1};
  v.up = {0, 0, 1};
  v.fovYDeg = 50;
  v.zNear = 0.05;
  v.zFar = 10;
  return v;
}

Eigen::Vector3f onRay(const ViewSpec& v, const Eigen::Vector2d& px, double t) {
  const Ray r = rayThroughPixel(v, px);
  return (r.origin + t * r.direction).cast<float>();
}

TEST(RayThroughPixel, PointsOnTheRayProjectBackToThePixel) {
  for (const ViewSpec& v : {orbitingView(), sensorView(kinectIntrinsics())}) {
    for (const Eigen::Vector2d& px : {Eigen::Vector2d(0, 0), Eigen::Vector2d(1279, 719),
                                      Eigen::Vector2d(640.3, 12.7), Eigen::Vector2d(-20, 800)}) {
      const Ray r = rayThroughPixel(v, px);
      EXPECT_NEAR(r.direction.norm(), 1.0, 1e-14);
      EXPECT_EQ(r.origin, v.eye);
      for (double t : {0.3, 2.0, 7.5}) {
        const auto back = projectToPixel(v, r.origin + t * r.direction);
        ASSERT_TRUE(back);
        EXPECT_LT((*back - px).norm(), 1e-9);
      }
    }
  }
}

TEST(PickPoint, ReturnsTheFrontMostOfTwoPointsOnTheSameRay) {
  const ViewSpec v = orbitingView();
  const Eigen::Vector2d px(400, 300);
  const std::vector<Eigen::Vector3f> points = {onRay(v, px, 2.0), onRay(v, px, 1.2),
                                               onRay(v, {600, 300}, 0.5)};
  const auto pick = pickPoint(points, v, px);
  ASSERT_TRUE(pick);
  EXPECT_EQ(pick->index, 1u);
  EXPECT_LT(pick->pixelDistance, 1e-4);  // float positions
  EXPECT_NEAR(pick->depth, (worldToCamera(v) * points[1].cast<double>().homogeneous()).z(), 1e-12);

  const std::vector<std::uint8_t> mask = {1, 0, 1};  // the front one is hidden
  const auto behind = pickPoint(points, v, px, 4.0, &mask);
  ASSERT_TRUE(behind);
  EXPECT_EQ(behind->index, 0u);
  const std::vector<std::uint8_t> none = {0, 0, 1};
  EXPECT_FALSE(pickPoint(points, v, px, 4.0, &none));
  const std::vector<std::uint8_t> shortMask = {1};
  EXPECT_THROW(pickPoint(points, v, px, 4.0, &shortMask), Error);
}

TEST(PickPoint, IgnoresPointsOutsideTheRadiusAndOutsideTheDepthRange) {
  const ViewSpec v = orbitingView();
  const std::vector<Eigen::Vector3f> points = {onRay(v, {405, 300}, 1.0)};
  EXPECT_FALSE(pickPoint(points, v, {400, 300}, 4.0));
  const auto wide = pickPoint(points, v, {400, 300}, 6.0);
  ASSERT_TRUE(wide);
  EXPECT_NEAR(wide->pixelDistance, 5.0, 1e-3);
  EXPECT_FALSE(pickPoint({onRay(v, {400, 300}, -1.0)}, v, {400, 300}));  // behind the eye
  EXPECT_FALSE(pickPoint({onRay(v, {400, 300}, 0.01)}, v, {400, 300}));  // before zNear
  EXPECT_FALSE(pickPoint({onRay(v, {400, 300}, 50.0)}, v, {400, 300}));  // past zFar
  EXPECT_FALSE(pickPoint({}, v, {400, 300}));
}

TEST(PickPoint, PicksWhatIsUnderTheCursorNotTheNearestSurfaceInTheDisc) {
  const ViewSpec v = orbitingView();
  const Eigen::Vector2d px(400, 300);
  // A near point 3 px off the cursor and a far one right under it: the click means the far
  // one, which nothing hides.
  const std::vector<Eigen::Vector3f> points = {onRay(v, {403, 300}, 1.0), onRay(v, px, 1.5)};
  const auto pick = pickPoint(points, v, px);
  ASSERT_TRUE(pick);
  EXPECT_EQ(pick->index, 1u);
  // Half a pixel in front of it, a near point hides it.
  const std::vector<Eigen::Vector3f> hidden = {onRay(v, {400.5, 300}, 1.0), onRay(v, px, 1.5)};
  const auto front = pickPoint(hidden, v, px);
  ASSERT_TRUE(front);
  EXPECT_EQ(front->index, 0u);
}

TEST(PickPoint, LargeCloudPicksTheVisiblePointNearestTheCursor) {
  const ViewSpec v = orbitingView();
  SplitMix64 rng(7);
  std::vector<Eigen::Vector3f> points(300000);
  for (auto& p : points)
    p = Eigen::Vector3f(rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() * 0.5);
  for (const Eigen::Vector2d& px : {Eigen::Vector2d(640, 360), Eigen::Vector2d(500.5, 410.25)}) {
    const std::vector<std::size_t> visible = pointsInBrush(points, v, px, 4.0);
    ASSERT_FALSE(visible.empty());
    std::size_t expected = visible[0];
    double best = 1e30;
    for (std::size_t i : visible) {
      const double d = (*projectToPixel(v, points[i].cast<double>()) - px).norm();
      if (d < best) {
        best = d;
        expected = i;
      }
    }
    const auto pick = pickPoint(points, v, px);
    ASSERT_TRUE(pick);
    EXPECT_EQ(pick->index, expected);
    EXPECT_NEAR(pick->pixelDistance, best, 1e-9);
  }
}

Grasp graspAt(const Eigen::Vector3d& t, double yawRad = 0) {
  Grasp g;
  g.width = 0.06;
  g.depth = 0.02;
  g.rotation = Eigen::AngleAxisd(yawRad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  g.translation = t;
  return g;
}

// The middle of the left finger's box, in the world.
Eigen::Vector3d leftFingerCentre(const Grasp& g, const DrawingGripper& s) {
  const Eigen::Vector3d local(0.5 * (g.depth - s.depthBase - s.fingerWidth),
                              -(0.5 * g.width + 0.5 * s.fingerWidth), 0);
  return g.rotation * local + g.translation;
}

TEST(PickGrasp, FindsTheGripperUnderTheCursorAndTheNearerOfTwoOnARay) {
  const ViewSpec v = sensorView(kinectIntrinsics());
  const DrawingGripper s = drawingGripper();
  const Grasp a = graspAt({0.05, 0.02, 0.6}, 0.3);
  const Eigen::Vector2d px = *projectToPixel(v, leftFingerCentre(a, s));
  const Ray ray = rayThroughPixel(v, px);
  // b is a moved 0.2 m further along the same ray, and listed first.
  Grasp b = a;
  b.translation += 0.2 * ray.direction;
  const Grasp other = graspAt({-0.2, -0.1, 0.7});
  EXPECT_EQ(pickGrasp({b, a, other}, v, px, 4.0, s), std::optional<std::size_t>(1));
  EXPECT_EQ(pickGrasp({b, other}, v, px, 4.0, s), std::optional<std::size_t>(0));
  const std::vector<std::uint8_t> shown = {1, 0, 1};
  EXPECT_EQ(pickGrasp({b, a, other}, v, px, 4.0, s, &shown), std::optional<std::size_t>(0));
  const Eigen::Vector2d otherPx = *projectToPixel(v, leftFingerCentre(other, s));
  EXPECT_EQ(pickGrasp({b, a, other}, v, otherPx, 4.0, s), std::optional<std::size_t>(2));
  const std::vector<std::uint8_t> wrong = {1};
  EXPECT_THROW(pickGrasp({b, a}, v, px, 4.0, s, &wrong), Error);
}

TEST(PickGrasp, FallsBackToTheNearestProjectedGripperWithinTheRadius) {
  const ViewSpec v = sensorView(kinectIntrinsics());
  const DrawingGripper s = drawingGripper();
  const GraspGroup grasps = {graspAt({0.1, 0.0, 0.6}), graspAt({-0.1, 0.0, 0.6})};
  // The grasp point lies between the fingers, where no triangle is.
  const Eigen::Vector2d between = *projectToPixel(v, grasps[1].translation);
  EXPECT_EQ(pickGrasp(grasps, v, between, 4.0, s), std::optional<std::size_t>(1));
  EXPECT_EQ(pickGrasp(grasps, v, between + Eigen::Vector2d(0, 3), 4.0, s),
            std::optional<std::size_t>(1));
  EXPECT_FALSE(pickGrasp(grasps, v, {640, 20}, 4.0, s));
  EXPECT_FALSE(pickGrasp({}, v, between, 4.0, s));
}

TEST(PointsInBrush, PaintsTheFrontSurfaceNotWhatIsBehindIt) {
  const ViewSpec v = sensorView(kinectIntrinsics());
  const PinholeIntrinsics k = *v.intrinsics;
  // A dense front sheet at 0.5 m with a table sheet behind it at 0.8 m, one point per pixel
  // each, over a 21×21 pixel patch; and a slanted sheet elsewhere.
  std::vector<Eigen::Vector3f> points;
  const auto at = [&](double u, double row, double z) {
    return Eigen::Vector3f((u - k.cx) * z / k.fx, (row - k.cy) * z / k.fy, z);
  };
  for (int dy = -10; dy <= 10; ++dy)
    for (int dx = -10; dx <= 10; ++dx) {
      points.push_back(at(400 + dx, 300 + dy, 0.5));
      points.push_back(at(400 + dx + 0.3, 300 + dy + 0.3, 0.8));
      points.push_back(at(800 + dx, 300 + dy, 0.5 + 0.002 * dx));  // 2 mm per pixel: steep
    }
  const auto brush = pointsInBrush(points, v, {400, 300}, 5.5);
  ASSERT_FALSE(brush.empty());
  std::size_t inDisc = 0;
  for (int dy = -10; dy <= 10; ++dy)
    for (int dx = -10; dx <= 10; ++dx)
      inDisc += dx * dx + dy * dy <= 30;
  EXPECT_EQ(brush.size(), inDisc);
  for (std::size_t i : brush)
    EXPECT_EQ(i % 3, 0u);  // front sheet only
  EXPECT_TRUE(std::is_sorted(brush.begin(), brush.end()));

  const auto all =
      pointsInBrush(points, v, {400, 300}, 5.5, nullptr, std::numeric_limits<double>::infinity());
  EXPECT_GT(all.size(), brush.size());

  // A slanted surface is painted across the whole brush, not just near its front-most point.
  const auto slanted = pointsInBrush(points, v, {800, 300}, 5.5);
  EXPECT_EQ(slanted.size(), inDisc);

  std::vector<std::uint8_t> mask(points.size(), 1);
  for (std::size_t i : brush)
    mask[i] = 0;
  const auto masked = pointsInBrush(points, v, {400, 300}, 5.5, &mask);
  for (std::size_t i : masked)
    EXPECT_EQ(i % 3, 1u);  // with the front hidden, the table behind is painted
  EXPECT_FALSE(masked.empty());
}

}  // namespace
}  // namespace graspscope
