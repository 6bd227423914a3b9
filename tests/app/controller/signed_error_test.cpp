// graspscope: tests/app/controller/signed_error_test.cpp — `error` (pred − GT) is drawn on a
// diverging map centred at 0 over a symmetric range, in the window and headless alike, and the
// legend says so.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/scene/point_style.h"
#include "tests/app/controller/viewer_fixture.h"

namespace graspscope {
namespace {

class SignedError : public test::ViewerDataset {};

float maxAbs(const ScalarField& f) {
  float m = 0.f;
  for (float v : f.values)
    if (std::isfinite(v)) m = std::max(m, std::fabs(v));
  return m;
}

TEST(SignedErrorStyle, CentredRangeIsSymmetricAboutZero) {
  PointCloud cloud;
  cloud.positions.assign(3, Eigen::Vector3f::Zero());
  cloud.setField({"d", {-0.99f, 0.1f, 0.45f}, false});
  PictureStyle style;
  style.points.source = ColorSource::Field;
  style.points.field = "d";
  EXPECT_FLOAT_EQ(resolvePointStyle(cloud, style, "x").range.min, -0.99f);
  EXPECT_FLOAT_EQ(resolvePointStyle(cloud, style, "x").range.max, 0.45f);
  style.points.centredAtZero = true;
  const ResolvedPointStyle r = resolvePointStyle(cloud, style, "x");
  EXPECT_FLOAT_EQ(r.range.min, -0.99f);
  EXPECT_FLOAT_EQ(r.range.max, 0.99f);
  ASSERT_TRUE(r.legend.has_value());
  EXPECT_FLOAT_EQ(r.legend->range.max, 0.99f);
  // A range the user fixed is used as given.
  style.points.range = ValueRange{-0.2f, 0.5f};
  EXPECT_FLOAT_EQ(resolvePointStyle(cloud, style, "x").range.min, -0.2f);
  EXPECT_FLOAT_EQ(resolvePointStyle(cloud, style, "x").range.max, 0.5f);
  // All zeros: 0 still at the centre, not a degenerate range.
  cloud.setField({"d", {0.f, 0.f, 0.f}, false});
  style.points.range.reset();
  EXPECT_FLOAT_EQ(resolvePointStyle(cloud, style, "x").range.min, -1.f);
  EXPECT_FLOAT_EQ(resolvePointStyle(cloud, style, "x").range.max, 1.f);
}

TEST_F(SignedError, TheWindowDrawsErrorOnCoolwarmCentredAtZero) {
  app::ViewerOptions o = options(freshRoot("signed_error"));
  o.session.bundle = bundle_;
  o.session.grasps.clear();
  o.settings.color = "graspness";
  app::ViewerController c(o);
  EXPECT_EQ(c.model().settings.colormap, "viridis");
  c.model().settings.color = "error";
  c.update();
  EXPECT_EQ(c.model().settings.colormap, "coolwarm");
  const ResolvedPointStyle& p = c.picture().points;
  EXPECT_EQ(p.style.colormap, ColormapId::Coolwarm);
  const float m = maxAbs(*c.session().cloud().field("error"));
  ASSERT_GT(m, 0.f);
  EXPECT_FLOAT_EQ(p.range.min, -m);
  EXPECT_FLOAT_EQ(p.range.max, m);
  ASSERT_TRUE(p.legend.has_value());
  EXPECT_NE(p.legend->title.find("pred - GT"), std::string::npos) << p.legend->title;
  EXPECT_NE(p.legend->title.find("0 at centre"), std::string::npos) << p.legend->title;
  // Back to a plain field: the colormap nobody chose follows; one the user chose stays.
  c.model().settings.color = "graspness";
  c.update();
  EXPECT_EQ(c.model().settings.colormap, "viridis");
  c.model().settings.colormap = "turbo";
  c.update();
  c.model().settings.color = "error";
  c.update();
  EXPECT_EQ(c.model().settings.colormap, "turbo");
}

}  // namespace
}  // namespace graspscope
