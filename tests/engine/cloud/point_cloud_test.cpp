// graspscope: tests/engine/cloud/point_cloud_test.cpp
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>

#include "engine/cloud/point_cloud.h"
#include "engine/core/error.h"
#include "engine/geometry/plane_fit.h"
#include "engine/scene/point_style.h"
#include "engine/scene/procedural_scene.h"

namespace graspscope {
namespace {

TEST(PointCloud, FieldsMustMatchThePointCount) {
  PointCloud c;
  c.positions = {{0, 0, 0}, {1, 0, 0}};
  EXPECT_THROW(c.setField({"g", {1.f}, false}), Error);
  c.setField({"g", {1.f, 2.f}, false});
  c.setField({"g", {3.f, 4.f}, false});  // replaces
  ASSERT_EQ(c.fields().size(), 1u);
  EXPECT_EQ(c.field("g")->values[1], 4.f);
}

TEST(PointCloud, NonFinitePointsAreFoundAndDropped) {
  PointCloud c;
  c.positions = {{0, 0, 0}, {NAN, 0, 0}, {1, 2, 3}, {0, INFINITY, 0}};
  c.colors = {{1, 1, 1}, {2, 2, 2}, {3, 3, 3}, {4, 4, 4}};
  EXPECT_EQ(firstNonFinitePoint(c), 1u);
  try {
    requireFinite(c, "cloud.npy");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cloud.npy: 2 of 4 points have NaN"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(dropNonFinite(c), 2u);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.colors[1], (Rgb8{3, 3, 3}));
}

TEST(PlaneFit, FindsTheTableUnderClutter) {
  const PointCloud scene = makeTableTopScene();
  const auto plane = fitDominantPlane(scene.positions);
  ASSERT_TRUE(plane);
  EXPECT_NEAR(std::fabs(plane->normal.z()), 1.f, 1e-4f);
  EXPECT_NEAR(plane->offset, 0.f, 1e-3f);  // within a millimetre: object bases touch the table
  EXPECT_FALSE(fitDominantPlane({{0, 0, 0}, {1, 0, 0}}).has_value());
}

TEST(PlaneFit, SensorCloudGetsUpTowardTheCamera) {
  PointCloud c;  // a tilted table 0.6 m in front of a camera (x right, y down, z forward)
  const Eigen::Vector3f n = Eigen::Vector3f(0, -0.5f, -0.8f).normalized();
  const Eigen::Vector3f u = n.unitOrthogonal(), v = n.cross(u);
  for (int i = -50; i <= 50; ++i)
    for (int j = -50; j <= 50; ++j)
      c.positions.push_back(Eigen::Vector3f(0, 0, 0.6f) + 0.004f * (i * u + j * v));
  ASSERT_TRUE(alignFrameToSupportPlane(c));
  EXPECT_GT(c.frame.up.dot(n), 0.999f);
  EXPECT_NEAR(c.frame.front.dot(c.frame.up), 0.f, 1e-5f);
  addHeightField(c);
  EXPECT_NEAR(finiteRange(c.field("height")->values).max, 0.f, 1e-4f);
}

TEST(PointStyle, ResolvesFieldsAndRefusesUnknownOnes) {
  const PointCloud scene = makeTableTopScene();
  PictureStyle p;
  p.points.source = ColorSource::Field;
  p.points.field = "height";
  const ResolvedPointStyle r = resolvePointStyle(scene, p, "scene");
  EXPECT_EQ(r.range, finiteRange(scene.field("height")->values));
  ASSERT_TRUE(r.legend);
  EXPECT_EQ(r.legend->title, "height");

  p.points.field = "label";
  const ResolvedPointStyle l = resolvePointStyle(scene, p, "scene");
  EXPECT_EQ(l.style.colormap, ColormapId::Categorical);
  EXPECT_EQ(l.legend->categories, (std::vector<int>{0, 1, 2, 3, 4}));

  p.points.field = "graspness";
  EXPECT_THROW(resolvePointStyle(scene, p, "scene"), Error);
  PointCloud bare;
  bare.positions = {{0, 0, 0}};
  PictureStyle rgb;
  EXPECT_THROW(resolvePointStyle(bare, rgb, "bare.npy"), Error);
}

}  // namespace
}  // namespace graspscope
