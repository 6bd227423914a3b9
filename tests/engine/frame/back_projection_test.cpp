// graspscope: tests/engine/frame/back_projection_test.cpp
#include <gtest/gtest.h>

#include "engine/core/error.h"
#include "engine/frame/rgbd_frame.h"

namespace graspscope {
namespace {

RgbdFrame smallFrame() {
  RgbdFrame f;
  f.source = "test-frame";
  f.width = 4;
  f.height = 3;
  f.depth = {0,   1000, 1200, 0,    //
             500, 0,    0,    800,  //
             900, 900,  0,    1};
  f.intrinsics = {2.0, 4.0, 1.5, 1.0, 4, 3};
  f.factorDepth = 1000;
  for (int i = 0; i < 12; ++i)
    f.color.push_back({std::uint8_t(i), std::uint8_t(2 * i), 7});
  return f;
}

TEST(BackProjection, KeepsValidPixelsInRowMajorOrderWithGraspNetMath) {
  const BackProjection bp = backProject(smallFrame());
  ASSERT_EQ(bp.cloud.size(), 7u);
  EXPECT_EQ(bp.pixelIndex, (std::vector<std::int32_t>{1, 2, 4, 7, 8, 9, 11}));
  // pixel 2 = (u=2, v=0), depth 1.2 m: x = (2-1.5)*1.2/2, y = (0-1)*1.2/4
  EXPECT_FLOAT_EQ(bp.cloud.positions[1].x(), 0.3f);
  EXPECT_FLOAT_EQ(bp.cloud.positions[1].y(), -0.3f);
  EXPECT_FLOAT_EQ(bp.cloud.positions[1].z(), 1.2f);
  EXPECT_EQ(bp.cloud.colors[1], (Rgb8{2, 4, 7}));
  EXPECT_FLOAT_EQ(bp.cloud.field("depth")->values[6], 0.001f);
  ASSERT_NE(bp.cloud.field("height"), nullptr);
}

TEST(BackProjection, MaskRemovesPixels) {
  RgbdFrame f = smallFrame();
  f.mask = {1, 1, 0, 1, 1, 1, 1, 0, 1, 1, 1, 1};
  const BackProjection bp = backProject(f);
  EXPECT_EQ(bp.pixelIndex, (std::vector<std::int32_t>{1, 4, 8, 9, 11}));
}

TEST(BackProjection, LabelBecomesACategoricalField) {
  RgbdFrame f = smallFrame();
  f.label = std::vector<std::uint16_t>(12, 0);
  f.label[2] = 7;
  const BackProjection bp = backProject(f);
  const ScalarField* label = bp.cloud.field("label");
  ASSERT_NE(label, nullptr);
  EXPECT_TRUE(label->categorical);
  EXPECT_EQ(label->values[1], 7.f);
  EXPECT_EQ(label->values[0], 0.f);
}

TEST(BackProjection, RefusesFramesThatDoNotFit) {
  RgbdFrame f = smallFrame();
  f.factorDepth = 0;
  EXPECT_THROW(backProject(f), Error);
  f = smallFrame();
  f.intrinsics.cx = 600;  // intrinsics of a bigger image
  try {
    backProject(f);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("do not fit the 4x3 depth image"), std::string::npos)
        << e.what();
    EXPECT_EQ(e.path(), "test-frame");
  }
  f = smallFrame();
  f.color.pop_back();
  EXPECT_THROW(backProject(f), Error);
}

}  // namespace
}  // namespace graspscope
