// graspscope: tests/engine/color/colormap_test.cpp
#include <gtest/gtest.h>

#include "engine/color/colormap.h"

namespace graspscope {
namespace {

TEST(Colormap, GraspNetIsRedForGoodBlueForBad) {
  const Colormap& m = colormap(ColormapId::GraspNet);
  EXPECT_EQ(toRgb8(m.sample(1.f)), (Rgb8{255, 0, 0}));
  EXPECT_EQ(toRgb8(m.sample(0.f)), (Rgb8{0, 0, 255}));
  const Eigen::Vector3f mid = m.sample(0.25f);
  EXPECT_NEAR(mid.x(), 0.25f, 1e-6f);  // (s, 0, 1 - s) exactly, as graspnetAPI colours grasps
  EXPECT_NEAR(mid.z(), 0.75f, 1e-6f);
}

TEST(Colormap, ViridisEndpointsMatchMatplotlib) {
  // matplotlib's viridis starts at #440154 and ends at #fde725; the polynomial fit stays within
  // 5 steps of 255 of both (its worst error is at the yellow end).
  const Rgb8 lo = toRgb8(colormap(ColormapId::Viridis).sample(0.f));
  const Rgb8 hi = toRgb8(colormap(ColormapId::Viridis).sample(1.f));
  EXPECT_NEAR(lo.r, 0x44, 5);
  EXPECT_NEAR(lo.g, 0x01, 5);
  EXPECT_NEAR(lo.b, 0x54, 5);
  EXPECT_NEAR(hi.r, 0xfd, 5);
  EXPECT_NEAR(hi.g, 0xe7, 5);
  EXPECT_NEAR(hi.b, 0x25, 5);
}

TEST(Colormap, SampleClampsAndInterpolatesTheTable) {
  const Colormap& m = colormap(ColormapId::Turbo);
  EXPECT_EQ(m.sample(-3.f), m.table().front());
  EXPECT_EQ(m.sample(7.f), m.table().back());
  EXPECT_EQ(m.sample(std::numeric_limits<float>::quiet_NaN()), m.table().front());
  const Eigen::Vector3f between = m.sample(0.5f / 255.f);
  EXPECT_TRUE(between.isApprox(0.5f * (m.table()[0] + m.table()[1]), 1e-5f));
}

TEST(Colormap, CategoricalPaletteWrapsAndKeepsBackgroundGrey) {
  const Colormap& m = colormap(ColormapId::Categorical);
  EXPECT_TRUE(m.categorical());
  EXPECT_EQ(m.category(0), m.category(256));
  EXPECT_EQ(m.category(-1), m.category(255));
  EXPECT_NEAR(m.category(0).x(), m.category(0).y(), 1e-6f);
  EXPECT_FALSE(m.category(1).isApprox(m.category(2)));
}

TEST(Colormap, NamesRoundTrip) {
  for (auto name : colormapNames()) {
    const auto id = colormapFromName(name);
    ASSERT_TRUE(id.has_value()) << name;
    EXPECT_EQ(colormap(*id).name(), name);
  }
  EXPECT_FALSE(colormapFromName("jet").has_value());
}

TEST(ValueRange, IgnoresNonFiniteValues) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(finiteRange({3.f, nan, -1.f, std::numeric_limits<float>::infinity()}),
            (ValueRange{-1.f, 3.f}));
  EXPECT_EQ(finiteRange({nan}), (ValueRange{0.f, 1.f}));
}

}  // namespace
}  // namespace graspscope
