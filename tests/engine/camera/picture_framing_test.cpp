// graspscope: tests/engine/camera/picture_framing_test.cpp — what makes report and overlay pictures
// legible: framing content into an area, grippers thick enough for the picture, muted points
// under verdict colours, and grasp colours over the scores present.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "engine/camera/view_fit.h"
#include "engine/color/colormap.h"
#include "engine/core/random.h"
#include "engine/scene/grasp_style.h"

namespace graspscope {
namespace {

// A 640×360 Kinect view (the report's size) and content low and to the side of it.
ViewSpec reportCamera() {
  return resizeView(sensorView(kinectIntrinsics()), 640, 360);
}

std::vector<Eigen::Vector3d> offCentreContent() {
  SplitMix64 rng(7);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 500; ++i)
    pts.emplace_back(-0.05 + 0.12 * rng.uniform(), 0.05 + 0.08 * rng.uniform(),
                     0.55 + 0.15 * rng.uniform());
  return pts;
}

TEST(FitViewToContent, EveryPointLandsInsideTheAreaAndTheBoxFillsIt) {
  const ViewSpec camera = reportCamera();
  const PixelRect area{0, 0, 430, 360};
  const double margin = 0.04;
  const ViewSpec fitted = fitViewToContent(camera, offCentreContent(), area, margin);
  ASSERT_TRUE(fitted.intrinsics);
  EXPECT_EQ(fitted.eye, camera.eye);
  EXPECT_EQ(fitted.target, camera.target);
  EXPECT_NEAR(fitted.intrinsics->fy / fitted.intrinsics->fx,
              camera.intrinsics->fy / camera.intrinsics->fx, 1e-12);  // square pixels kept
  double lo[2] = {1e9, 1e9}, hi[2] = {-1e9, -1e9};
  for (const auto& p : offCentreContent()) {
    const auto px = projectToPixel(fitted, p);
    ASSERT_TRUE(px);
    const double edge[2] = {px->x() + 0.5, px->y() + 0.5};  // pixel centres are at u + 0.5
    for (int a = 0; a < 2; ++a) {
      lo[a] = std::min(lo[a], edge[a]);
      hi[a] = std::max(hi[a], edge[a]);
    }
  }
  const double mx = margin * 430, my = margin * 360;
  EXPECT_GE(lo[0], area.x0 + mx - 1e-6);
  EXPECT_LE(hi[0], area.x1 - mx + 1e-6);
  EXPECT_GE(lo[1], area.y0 + my - 1e-6);
  EXPECT_LE(hi[1], area.y1 - my + 1e-6);
  // Tight on one axis, centred on both.
  const bool tightX = std::abs((hi[0] - lo[0]) - (430 - 2 * mx)) < 1e-6;
  const bool tightY = std::abs((hi[1] - lo[1]) - (360 - 2 * my)) < 1e-6;
  EXPECT_TRUE(tightX || tightY);
  EXPECT_NEAR(0.5 * (lo[0] + hi[0]), 215, 1e-6);
  EXPECT_NEAR(0.5 * (lo[1] + hi[1]), 180, 1e-6);
}

TEST(FitViewToContent, NothingToFrameKeepsTheView) {
  const ViewSpec camera = reportCamera();
  EXPECT_EQ(fitViewToContent(camera, {}, {0, 0, 640, 360}), camera);
  EXPECT_EQ(fitViewToContent(camera, {{0, 0, -1}, {0, 1, -2}}, {0, 0, 640, 360}), camera);
}

Grasp graspAt(const Eigen::Vector3d& t, double score) {
  Grasp g;
  g.score = score;
  g.width = 0.05;
  g.depth = 0.02;
  g.height = 0.02;
  g.rotation = Eigen::Matrix3d::Identity();
  g.translation = t;
  return g;
}

TEST(PictureGripper, FingersAreThickEnoughForThePictureAndNeverThinner) {
  DrawingGripper spec;
  spec.height = spec.fingerWidth = 0.004;  // graspnetAPI's drawing gripper
  spec.tailLength = 0.04;
  spec.depthBase = 0.02;
  const GraspGroup grasps = {graspAt({0, 0, 0.6}, 1), graspAt({0.1, 0, 0.7}, 1),
                             graspAt({0, 0.1, 0.8}, 1)};
  const ViewSpec small = reportCamera();
  const double want = gripperPixelsFor(640, 360);
  EXPECT_GE(want, 3.0);
  const DrawingGripper thick = pictureGripper(spec, grasps, small, want);
  // The median grasp (at 0.7 m) is `want` pixels thick.
  EXPECT_NEAR(small.intrinsics->fy * thick.fingerWidth / 0.7, want, 1e-6);
  EXPECT_NEAR(thick.height, thick.fingerWidth, 1e-12);
  EXPECT_EQ(thick.tailLength, spec.tailLength);
  EXPECT_EQ(thick.depthBase, spec.depthBase);
  // Already thick enough (a close, large picture): the real gripper.
  const ViewSpec big = resizeView(sensorView(kinectIntrinsics()), 2560, 1440);
  const DrawingGripper same = pictureGripper(spec, {graspAt({0, 0, 0.2}, 1)}, big, 3.0);
  EXPECT_EQ(same.fingerWidth, spec.fingerWidth);
  EXPECT_GT(gripperPixelsFor(1280, 720), gripperPixelsFor(640, 360));
}

float saturation(const Eigen::Vector3f& c) {
  return c.maxCoeff() - c.minCoeff();
}

TEST(MutedColor, GreyerLighterAndInTheSameBrightnessOrder) {
  const Colormap& viridis = colormap(ColormapId::Viridis);
  float previous = -1;
  for (float t : {0.f, 0.25f, 0.5f, 0.75f, 1.f}) {
    const Eigen::Vector3f c = viridis.sample(t), m = mutedColor(c, 0.8f);
    EXPECT_LT(saturation(m), 0.5f * saturation(c) + 1e-6f) << t;
    EXPECT_GT(m.sum(), c.sum() - 1e-6f) << t;
    EXPECT_GT(m.sum(), previous) << t;
    previous = m.sum();
  }
  EXPECT_EQ(mutedColor({0.2f, 0.4f, 0.6f}, 0.f), Eigen::Vector3f(0.2f, 0.4f, 0.6f));
  // The viridis-purple table no longer looks like the "no contact" purple.
  const Eigen::Vector3f table = mutedColor(viridis.sample(0.f), 0.8f);
  EXPECT_LT(saturation(table), 0.06f);
}

TEST(GraspScoreColours, AutoRangeSpansTheScoresShownAndSaysSo) {
  const GraspGroup grasps = {graspAt({0, 0, 0.6}, 0.7), graspAt({0, 0, 0.6}, 1.0),
                             graspAt({0, 0, 0.6}, 0.9)};
  GraspStyle style;
  style.autoRange = true;
  const ResolvedGraspStyle r = resolveGraspStyle(grasps, {false, false, false}, style);
  EXPECT_FLOAT_EQ(r.range.min, 0.7f);
  EXPECT_FLOAT_EQ(r.range.max, 1.0f);
  ASSERT_TRUE(r.legend);
  EXPECT_EQ(r.legend->title, "grasp score (shown range 0.70-1.00)");
  EXPECT_FALSE(r.legend->clippedLow || r.legend->clippedHigh);
  // One score only: 0–1 keeps its colour meaningful, and the title says so.
  const ResolvedGraspStyle one = resolveGraspStyle({graspAt({0, 0, 0.6}, 0.8)}, {false}, style);
  EXPECT_EQ(one.range, (ValueRange{0.f, 1.f}));
  EXPECT_EQ(one.legend->title, "grasp score (all 0.80)");
  // An explicit range wins, with the plain title.
  style.range = ValueRange{0.f, 1.f};
  EXPECT_EQ(resolveGraspStyle(grasps, {false, false, false}, style).legend->title, "grasp score");
}

}  // namespace
}  // namespace graspscope
