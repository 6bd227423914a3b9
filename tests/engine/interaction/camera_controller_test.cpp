// graspscope: tests/engine/interaction/camera_controller_test.cpp
#include "engine/interaction/camera_controller.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/interaction/saved_views.h"

namespace graspscope {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A table scene camera: Z up, looking at the origin from the front and above.
CameraController tableCamera() {
  ViewSpec v;
  v.eye = {0.3, -1.2, 0.8};
  v.target = {0.05, 0.02, 0.1};
  v.up = {0, 0, 1};
  v.width = 1280;
  v.height = 720;
  return CameraController::fromViewSpec(v, {0, 0, 1});
}

double elevationDeg(const CameraController& c) {
  return std::asin(-c.forward().dot(c.worldUp)) * 180.0 / kPi;
}

Eigen::Vector2d project(const CameraController& c, const Eigen::Vector3d& p) {
  const auto px = projectToPixel(c.toViewSpec(), p);
  EXPECT_TRUE(px.has_value());
  return px.value_or(Eigen::Vector2d::Constant(NAN));
}

void expectSameRotation(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b, double tol) {
  EXPECT_LT((a.toRotationMatrix() - b.toRotationMatrix()).cwiseAbs().maxCoeff(), tol);
}

TEST(Turntable, KeepsWorldUpPointingUpInTheImageAndClampsPitch) {
  CameraController c = tableCamera();
  const Eigen::Vector2d start(640, 360);
  for (const Eigen::Vector2d& drag : {Eigen::Vector2d(150, 40), Eigen::Vector2d(-700, 900),
                                      Eigen::Vector2d(30, -2500), Eigen::Vector2d(900, 3000)}) {
    c = c.rotate(NavigationStyle::Turntable, start, start + drag);
    EXPECT_LE(std::abs(elevationDeg(c)), kMaxElevationDeg + 1e-9);
    // A short vertical stick at the target points up on screen (smaller row).
    const Eigen::Vector2d base = project(c, c.target),
                          tip = project(c, c.target + 0.05 * c.worldUp);
    EXPECT_LT(tip.y(), base.y());
    EXPECT_NEAR(c.right().dot(c.worldUp), 0.0, 1e-12);  // no roll
  }
  const CameraController top =
      tableCamera().rotate(NavigationStyle::Turntable, start, start + Eigen::Vector2d(0, 5000));
  EXPECT_NEAR(elevationDeg(top), kMaxElevationDeg, 1e-9);
  const CameraController bottom =
      tableCamera().rotate(NavigationStyle::Turntable, start, start + Eigen::Vector2d(0, -5000));
  EXPECT_NEAR(elevationDeg(bottom), -kMaxElevationDeg, 1e-9);
}

TEST(Turntable, DraggingDownRaisesTheEyeAndRightTurnsTheSceneWithTheCursor) {
  const CameraController c = tableCamera();
  const Eigen::Vector2d p(640, 360);
  const CameraController up = c.rotate(NavigationStyle::Turntable, p, p + Eigen::Vector2d(0, 20));
  EXPECT_GT(up.eye().z(), c.eye().z());
  // A point in front of the target moves right on screen when the drag goes right.
  const Eigen::Vector3d front =
      c.target - 0.1 * Eigen::Vector3d(c.forward().x(), c.forward().y(), 0);
  const CameraController right =
      c.rotate(NavigationStyle::Turntable, p, p + Eigen::Vector2d(20, 0));
  EXPECT_GT(project(right, front).x(), project(c, front).x());
}

TEST(Turntable, FullWidthDragIsHalfATurnAboutTheUpAxis) {
  const CameraController c = tableCamera();
  const Eigen::Vector2d from(0, 200), to(c.width, 200);
  const CameraController half = c.rotate(NavigationStyle::Turntable, from, to);
  const Eigen::Vector3d expected = Eigen::AngleAxisd(-kPi, c.worldUp) * (c.eye() - c.target);
  EXPECT_LT((half.eye() - half.target - expected).norm(), 1e-12);
  EXPECT_NEAR(elevationDeg(half), elevationDeg(c), 1e-9);
  EXPECT_EQ(half.target, c.target);
  const CameraController full = half.rotate(NavigationStyle::Turntable, from, to);
  expectSameRotation(full.orientation, c.orientation, 1e-12);
  // Deterministic: the same drag gives the same state, bit for bit.
  EXPECT_TRUE(half.orientation.coeffs() ==
              c.rotate(NavigationStyle::Turntable, from, to).orientation.coeffs());
}

TEST(Arcball, DragThereAndBackReturnsToTheStart) {
  const CameraController c0 = tableCamera();
  for (const auto& [a, b] : {std::pair{Eigen::Vector2d(640, 360), Eigen::Vector2d(700, 300)},
                             {Eigen::Vector2d(100, 650), Eigen::Vector2d(1200, 20)},
                             {Eigen::Vector2d(1279, 0), Eigen::Vector2d(0, 719)}}) {
    const CameraController there = c0.rotate(NavigationStyle::Arcball, a, b);
    EXPECT_GT((there.orientation.toRotationMatrix() - c0.orientation.toRotationMatrix()).norm(),
              1e-3);
    const CameraController back = there.rotate(NavigationStyle::Arcball, b, a);
    expectSameRotation(back.orientation, c0.orientation, 1e-9);
    EXPECT_LT((back.eye() - c0.eye()).norm(), 1e-9);
    EXPECT_EQ(back.target, c0.target);
    EXPECT_EQ(back.distance, c0.distance);
  }
}

TEST(Arcball, SmallHorizontalDragTurnsLikeTheTurntable) {
  const CameraController c = tableCamera();
  const Eigen::Vector2d p(640, 360), q(660, 360);
  const Eigen::Vector3d arc = c.rotate(NavigationStyle::Arcball, p, q).eye() - c.eye();
  const Eigen::Vector3d turn = c.rotate(NavigationStyle::Turntable, p, q).eye() - c.eye();
  EXPECT_GT(arc.normalized().dot(turn.normalized()), 0.9);
}

TEST(ZoomToCursor, KeepsTheFocalPlanePointUnderTheCursor) {
  const CameraController fov = tableCamera();
  const CameraController sensor = CameraController::sensor(kinectIntrinsics(), {0, -1, 0}, 0.7);
  for (const CameraController& c : {fov, sensor}) {
    for (double steps : {2.0, -3.0, 0.5}) {
      const Eigen::Vector2d cursor(1000.25, 130.5);
      const Eigen::Vector3d anchor = c.pointAtDepth(cursor, c.distance);
      const CameraController z = c.zoomToCursor(steps, cursor);
      EXPECT_NEAR(z.distance, c.distance * std::pow(kZoomFactorPerStep, steps), 1e-12);
      EXPECT_LT((project(z, anchor) - cursor).norm(), 1e-6);
      expectSameRotation(z.orientation, c.orientation, 1e-15);
    }
  }
  EXPECT_FALSE(sensor.zoomToCursor(1, {10, 10}).intrinsics.has_value());
}

TEST(Pan, KeepsTheTargetDepthPointUnderTheCursor) {
  const CameraController sensor = CameraController::sensor(realsenseIntrinsics(), {0, -1, 0}, 0.6);
  for (const CameraController& c : {tableCamera(), sensor}) {
    const Eigen::Vector2d cursor(300, 500), delta(-45.5, 12.25);
    const Eigen::Vector3d p = c.pointAtDepth(cursor, c.distance);
    const CameraController moved = c.pan(delta);
    EXPECT_LT((project(moved, p) - (cursor + delta)).norm(), 1e-6);
    EXPECT_NEAR(moved.distance, c.distance, 1e-15);
    EXPECT_EQ(moved.intrinsics.has_value(), c.intrinsics.has_value());
  }
}

TEST(OrbitAround, PutsThePointOnTheImageCentreKeepingTheDirection) {
  for (const CameraController& c :
       {tableCamera(), CameraController::sensor(kinectIntrinsics(), {0, -1, 0}, 0.8)}) {
    const Eigen::Vector3d point = c.pointAtDepth({200, 600}, 0.9 * c.distance);
    const CameraController o = c.orbitAround(point);
    EXPECT_LT((project(o, point) - Eigen::Vector2d(639.5, 359.5)).norm(), 1e-6);
    expectSameRotation(o.orientation, c.orientation, 1e-15);
    EXPECT_NEAR(o.distance, 0.9 * c.distance, 1e-9);
    EXPECT_NEAR(o.eye().dot(c.forward()), c.eye().dot(c.forward()), 1e-9);  // slid sideways
  }
}

TEST(CameraController, ViewSpecRoundTrip) {
  const CameraController c = tableCamera().rotate(NavigationStyle::Arcball, {100, 100}, {900, 500});
  const CameraController back = CameraController::fromViewSpec(c.toViewSpec(), c.worldUp);
  expectSameRotation(back.orientation, c.orientation, 1e-12);
  EXPECT_LT((back.target - c.target).norm(), 1e-12);
  EXPECT_NEAR(back.distance, c.distance, 1e-12);
  EXPECT_EQ(back.toViewSpec().width, c.width);

  ViewSpec v;
  v.eye = {1, 2, 3};
  v.target = {0.1, -0.2, 0.4};
  v.up = {0.2, 0.1, 1};
  v.fovYDeg = 60;
  v.zNear = 0.2;
  v.zFar = 9;
  const ViewSpec w = CameraController::fromViewSpec(v, {0, 0, 1}).toViewSpec();
  EXPECT_LT((worldToCamera(w) - worldToCamera(v)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(w.fovYDeg, v.fovYDeg);
  EXPECT_EQ(w.zNear, v.zNear);
  EXPECT_EQ(w.zFar, v.zFar);
}

TEST(CameraController, SensorViewProjectsABackProjectedPixelToItself) {
  const PinholeIntrinsics k = kinectIntrinsics();
  const ViewSpec v = CameraController::sensor(k).toViewSpec();
  EXPECT_EQ(v.intrinsics, k);
  EXPECT_LT((worldToCamera(v) - worldToCamera(sensorView(k))).cwiseAbs().maxCoeff(), 1e-15);
  for (auto [u, row, z] : {std::tuple{0.0, 0.0, 0.4}, {1279.0, 719.0, 1.5}, {640.0, 360.0, 0.8}}) {
    const Eigen::Vector3d p((u - k.cx) * z / k.fx, (row - k.cy) * z / k.fy, z);
    const auto px = projectToPixel(v, p);
    ASSERT_TRUE(px);
    EXPECT_NEAR(px->x(), u, 1e-9);
    EXPECT_NEAR(px->y(), row, 1e-9);
  }
}

TEST(CameraController, LeavingTheSensorViewDoesNotJumpAtTheFocalPlane) {
  const CameraController s = CameraController::sensor(kinectIntrinsics(), {0, -1, 0}, 0.75);
  const CameraController f = s.withoutIntrinsics();
  EXPECT_FALSE(f.intrinsics.has_value());
  for (const Eigen::Vector2d& px : {Eigen::Vector2d(639.5, 359.5), Eigen::Vector2d(100, 650)}) {
    const Eigen::Vector3d p = s.pointAtDepth(px, s.distance);
    EXPECT_LT((project(f, p) - px).norm(), 0.5);  // fx and fy differ by 0.05 %
  }
}

TEST(CameraController, ResetFramesTheBoundsAndEnclosesThemInDepth) {
  Aabb box;
  box.min = {-0.3f, -0.2f, 0.0f};
  box.max = {0.4f, 0.3f, 0.25f};
  const CameraController c = tableCamera().zoomToCursor(5, {10, 10}).reset(box);
  const ViewSpec v = c.toViewSpec();
  const OrientedBox ob = OrientedBox::fromMinMax(box.min, box.max);
  for (const Eigen::Vector3f& corner : ob.corners()) {
    const Eigen::Vector2d px = project(c, corner.cast<double>());
    EXPECT_GE(px.x(), 0);
    EXPECT_LE(px.x(), c.width);
    EXPECT_GE(px.y(), 0);
    EXPECT_LE(px.y(), c.height);
    const double z = (worldToCamera(v) * corner.cast<double>().homogeneous()).z();
    EXPECT_GT(z, v.zNear);
    EXPECT_LT(z, v.zFar);
  }
  EXPECT_GT(c.sceneRadius, 0);
  // Zooming far in keeps the scene's far side inside the far plane.
  const CameraController close = c.zoomToCursor(12, {640, 360});
  const ViewSpec cv = close.toViewSpec();
  EXPECT_GT(cv.zFar, (c.target - close.eye()).norm() + 0.5 * ob.radius());
  EXPECT_GT(cv.zNear, 0);
}

TEST(CameraController, ResizeKeepsFieldOfViewOrScalesIntrinsics) {
  const CameraController c = tableCamera().resize(640, 480);
  EXPECT_EQ(c.width, 640);
  EXPECT_EQ(c.fovYDeg, tableCamera().fovYDeg);
  const CameraController s = CameraController::sensor(kinectIntrinsics()).resize(640, 360);
  ASSERT_TRUE(s.intrinsics);
  EXPECT_NEAR(s.intrinsics->fx, kinectIntrinsics().fx / 2, 1e-12);
  EXPECT_EQ(s.intrinsics->width, 640);
  EXPECT_EQ(s.resize(0, 0).width, 640);  // a minimised window keeps the last size
}

TEST(FrontFor, MatchesTheCloudFrameDefaults) {
  EXPECT_EQ(frontFor({0, 0, 1}), Eigen::Vector3d(0, -1, 0));
  EXPECT_EQ(frontFor({0, -1, 0}), Eigen::Vector3d(0, 0, -1));
}

TEST(SavedViews, AddReplaceFindRemove) {
  SavedViews views;
  ViewSpec a, b;
  b.fovYDeg = 30;
  EXPECT_EQ(views.unusedName(), "view 1");
  EXPECT_TRUE(views.add("front", a));
  EXPECT_TRUE(views.add("top", b));
  EXPECT_FALSE(views.add("front", b));  // replaced in place
  ASSERT_EQ(views.size(), 2u);
  EXPECT_EQ(views.views[0].first, "front");
  ASSERT_NE(views.find("front"), nullptr);
  EXPECT_EQ(views.find("front")->fovYDeg, 30);
  EXPECT_EQ(views.find("side"), nullptr);
  EXPECT_TRUE(views.remove("front"));
  EXPECT_FALSE(views.remove("front"));
  EXPECT_EQ(views.views[0].first, "top");
  views.add("view 1", a);
  EXPECT_EQ(views.unusedName(), "view 2");
}

}  // namespace
}  // namespace graspscope
