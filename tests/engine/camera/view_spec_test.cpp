// graspscope: tests/engine/camera/view_spec_test.cpp
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "engine/camera/view_spec.h"

namespace graspscope {
namespace {

Eigen::Vector2d toWindowPixel(const ViewSpec& v, const Eigen::Vector3d& p) {
  // What OpenGL does with our matrix: clip → NDC → window, with y flipped to image rows.
  const Eigen::Vector4d clip = (cameraToClip(v) * worldToCamera(v)) * p.homogeneous();
  const Eigen::Vector2d ndc = clip.head<2>() / clip.w();
  return {(ndc.x() + 1) * 0.5 * v.width, v.height - (ndc.y() + 1) * 0.5 * v.height};
}

TEST(SensorView, BackProjectedPixelLandsOnItsPixelCentre) {
  const PinholeIntrinsics k{631.54864502, 631.20751953, 638.43517329, 366.49904066, 1280, 720};
  const ViewSpec v = sensorView(k);
  for (auto [u, vv, z] :
       {std::tuple{0, 0, 0.4}, {1279, 719, 1.5}, {242, 0, 0.409}, {640, 360, 0.8}}) {
    const Eigen::Vector3d p((u - k.cx) * z / k.fx, (vv - k.cy) * z / k.fy, z);
    const Eigen::Vector2d w = toWindowPixel(v, p);
    EXPECT_NEAR(w.x(), u + 0.5, 1e-6);  // the centre of pixel u
    EXPECT_NEAR(w.y(), vv + 0.5, 1e-6);
    const auto px = projectToPixel(v, p);
    ASSERT_TRUE(px);
    EXPECT_NEAR(px->x(), u, 1e-9);
    EXPECT_NEAR(px->y(), vv, 1e-9);
  }
}

TEST(SensorView, PointsBehindTheCameraDoNotProject) {
  const ViewSpec v = sensorView(kinectIntrinsics());
  EXPECT_FALSE(projectToPixel(v, {0, 0, -1}).has_value());
}

TEST(ViewSpec, FieldOfViewCameraCentresTheTarget) {
  ViewSpec v;
  v.eye = {1, 2, 3};
  v.target = {0, 0, 0};
  v.up = {0, 0, 1};
  v.width = 320;
  v.height = 240;
  const auto px = projectToPixel(v, v.target);
  ASSERT_TRUE(px);
  EXPECT_NEAR(px->x(), 159.5, 1e-9);
  EXPECT_NEAR(px->y(), 119.5, 1e-9);
  // Up in the world is up in the image (smaller row).
  const auto above = projectToPixel(v, {0, 0, 0.1});
  EXPECT_LT(above->y(), px->y());
}

TEST(ViewSpec, ResizeScalesIntrinsicsAboutPixelCentres) {
  const ViewSpec v = sensorView(kinectIntrinsics());
  const ViewSpec half = resizeView(v, 640, 360);
  const Eigen::Vector3d p(0.1, -0.05, 0.7);
  const auto full = projectToPixel(v, p), small = projectToPixel(half, p);
  EXPECT_NEAR((full->x() + 0.5) / 2, small->x() + 0.5, 1e-9);
  EXPECT_NEAR((full->y() + 0.5) / 2, small->y() + 0.5, 1e-9);
}

TEST(OrbitView, FramesTheBoundsInsideTheImage) {
  const OrientedBox box = OrientedBox::fromMinMax({-0.4f, -0.3f, 0.f}, {0.4f, 0.3f, 0.2f});
  const ViewSpec v = orbitView(box, CloudFrame{}, {}, 640, 480);
  double minX = 1e9, maxX = -1e9, minY = 1e9, maxY = -1e9;
  for (const auto& corner : box.corners()) {
    const Eigen::Vector3d c = corner.cast<double>();
    const auto px = projectToPixel(v, c);
    ASSERT_TRUE(px);
    minX = std::min(minX, px->x());
    maxX = std::max(maxX, px->x());
    minY = std::min(minY, px->y());
    maxY = std::max(maxY, px->y());
    const double z = (worldToCamera(v) * c.homogeneous()).z();
    EXPECT_GT(z, v.zNear);
    EXPECT_LT(z, v.zFar);
  }
  // Inside the 4 % margins, and tight on at least one side.
  EXPECT_GE(minX, 0.04 * 640 - 1e-3);
  EXPECT_LE(maxX, 0.96 * 640 + 1e-3);
  EXPECT_GE(minY, 0.04 * 480 - 1e-3);
  EXPECT_LE(maxY, 0.96 * 480 + 1e-3);
  EXPECT_TRUE(minX < 0.05 * 640 || maxX > 0.95 * 640 || minY < 0.05 * 480 || maxY > 0.95 * 480);
}

}  // namespace
}  // namespace graspscope
