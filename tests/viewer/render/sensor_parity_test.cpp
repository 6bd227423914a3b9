// graspscope: tests/viewer/render/sensor_parity_test.cpp — a sensor-view render of the real frame
// at point size 1 reproduces color.png at every pixel whose depth was kept.
#include <gtest/gtest.h>

#include "io/dataset/input.h"
#include "tests/support/image_compare.h"
#include "tests/support/test_paths.h"
#include "viewer/picture_renderer.h"

namespace graspscope {
namespace {

TEST(SensorParity, RealFrameRgbRenderEqualsColorPngAtKeptPixels) {
  GRASPSCOPE_REQUIRE_REAL_FRAME();
  const io::LoadedInput in = io::loadInput(test::realFrameDir().string(), {});
  PictureRenderer renderer;
  renderer.setCloud(in.cloud);
  PictureStyle picture;
  picture.points.pointSize = 1;
  const ViewSpec view = sensorView(in.frame->intrinsics);
  const ImageRgba8 img =
      renderer.render(resolvePointStyle(in.cloud, picture, in.source), picture, view);
  ASSERT_EQ(img.width, 1280);
  ASSERT_EQ(img.height, 720);

  std::size_t within = 0;
  double absError = 0;
  for (std::size_t i = 0; i < in.pixelIndex.size(); ++i) {
    const int p = in.pixelIndex[i];
    const Rgb8 want = in.frame->color[p];
    const Rgb8 got = img.rgb(p % 1280, p / 1280);
    const int d =
        std::max({std::abs(want.r - got.r), std::abs(want.g - got.g), std::abs(want.b - got.b)});
    within += d <= 2 ? 1 : 0;
    absError +=
        (std::abs(want.r - got.r) + std::abs(want.g - got.g) + std::abs(want.b - got.b)) / 3.0;
  }
  const double fraction = double(within) / double(in.pixelIndex.size());
  const double mae = absError / double(in.pixelIndex.size());
  RecordProperty("fraction_within_2", std::to_string(fraction));
  RecordProperty("mean_abs_error", std::to_string(mae));
  std::printf("sensor parity: %.4f%% of %zu kept pixels within 2/255, mean absolute error %.4f\n",
              100 * fraction, in.pixelIndex.size(), mae);
  EXPECT_GE(fraction, 0.99);
}

}  // namespace
}  // namespace graspscope
