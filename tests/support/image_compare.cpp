// graspscope: tests/support/image_compare.cpp
#include "tests/support/image_compare.h"

#include <cstdlib>
#include <filesystem>

#include "io/formats/png_io.h"
#include "tests/support/test_paths.h"

namespace graspscope::test {
namespace fs = std::filesystem;

ImageTolerance goldenTolerance() {
  return {2, 0.0004, 10};
}

ImageDiff compareImages(const ImageRgba8& expected, const ImageRgba8& actual, int perChannel) {
  ImageDiff d;
  d.sameSize = expected.width == actual.width && expected.height == actual.height;
  if (!d.sameSize) return d;
  double sum = 0;
  const std::size_t n = static_cast<std::size_t>(expected.width) * expected.height;
  for (std::size_t i = 0; i < n; ++i) {
    bool failed = false;
    for (int c = 0; c < 3; ++c) {
      const int delta = std::abs(int(expected.pixels[i * 4 + c]) - int(actual.pixels[i * 4 + c]));
      sum += delta;
      d.maxDelta = std::max(d.maxDelta, delta);
      failed |= delta > perChannel;
    }
    d.failedPixels += failed ? 1 : 0;
  }
  d.meanAbsError = n ? sum / (3.0 * static_cast<double>(n)) : 0;
  return d;
}

namespace {
ImageRgba8 toRgba(const io::PngImage& png) {
  ImageRgba8 img(png.width, png.height);
  for (std::size_t i = 0; i < static_cast<std::size_t>(png.width) * png.height; ++i) {
    for (int c = 0; c < 3; ++c)
      img.pixels[i * 4 + c] = png.data8[i * png.channels + (png.channels >= 3 ? c : 0)];
    img.pixels[i * 4 + 3] = 255;
  }
  return img;
}
}  // namespace

ImageRgba8 readPngRgba(const std::string& path) {
  return toRgba(io::readPng(path));
}

::testing::AssertionResult imagesMatch(const ImageRgba8& expected, const ImageRgba8& actual,
                                       const std::string& name, const std::string& expectedWhat) {
  const ImageTolerance tol = goldenTolerance();
  const ImageDiff d = compareImages(expected, actual, tol.perChannel);
  const std::size_t budget = std::min<std::size_t>(
      tol.maxFailedPixels, static_cast<std::size_t>(tol.maxFailedFraction * double(actual.width) *
                                                    double(actual.height)) +
                               1);
  if (d.sameSize && d.failedPixels <= budget) return ::testing::AssertionSuccess();

  const fs::path out = fs::path(GRASPSCOPE_TEST_OUTPUT_DIR) / "golden-failures";
  fs::create_directories(out);
  io::writePng((out / (name + ".actual.png")).string(), actual);
  io::writePng((out / (name + ".expected.png")).string(), expected);
  if (d.sameSize) {
    ImageRgba8 diff(actual.width, actual.height);
    for (std::size_t i = 0; i < diff.pixels.size(); i += 4) {
      int m = 0;
      for (int c = 0; c < 3; ++c)
        m = std::max(m, std::abs(int(expected.pixels[i + c]) - int(actual.pixels[i + c])));
      diff.pixels[i] = static_cast<std::uint8_t>(std::min(255, m * 8));
      diff.pixels[i + 3] = 255;
    }
    io::writePng((out / (name + ".diff.png")).string(), diff);
  }
  return ::testing::AssertionFailure()
         << name << " differs from " << expectedWhat << ": "
         << (d.sameSize
                 ? std::to_string(d.failedPixels) + " pixels off by > " +
                       std::to_string(tol.perChannel) + " (budget " + std::to_string(budget) +
                       "), max delta " + std::to_string(d.maxDelta)
                 : std::string("size differs: ") + std::to_string(actual.width) + "x" +
                       std::to_string(actual.height) + " vs " + std::to_string(expected.width) +
                       "x" + std::to_string(expected.height))
         << "; see " << out;
}

::testing::AssertionResult matchesGolden(const ImageRgba8& actual, const std::string& name) {
  const fs::path golden = goldenDir() / (name + ".png");
  const char* update = std::getenv("UPDATE_GOLDEN");
  if (update && std::string(update) == "1") {
    io::writePng(golden.string(), actual);
    return ::testing::AssertionSuccess() << "rewrote " << golden;
  }
  if (!fs::exists(golden))
    return ::testing::AssertionFailure()
           << "no golden " << golden << "; run with UPDATE_GOLDEN=1 to create it";
  return imagesMatch(readPngRgba(golden.string()), actual, name,
                     golden.string() + " (UPDATE_GOLDEN=1 refreshes it on purpose)");
}

}  // namespace graspscope::test
