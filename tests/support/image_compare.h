// graspscope: tests/support/image_compare.h — the one place that decides when two pictures
// are "the same". Every pixel test goes through here; no test picks its own tolerance.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "engine/image/image.h"

namespace graspscope::test {

/// How far two renders may differ and still match.
struct ImageTolerance {
  int perChannel;               ///< |Δ| per 8-bit channel counted as equal
  double maxFailedFraction;     ///< of all pixels
  std::size_t maxFailedPixels;  ///< absolute cap
};

/// The tolerance for golden images, after rerun's: 2/255 per channel (llvmpipe JIT-compiles
/// for the host CPU, so other CPUs may round differently) and at most 0.04 % of the pixels,
/// capped at 10 pixels. Our goldens are byte-identical run to run on the CI image.
ImageTolerance goldenTolerance();

/// Pixel statistics of a comparison.
struct ImageDiff {
  bool sameSize = false;
  std::size_t failedPixels = 0;  ///< pixels with any channel off by more than the tolerance
  int maxDelta = 0;
  double meanAbsError = 0;  ///< mean |Δ| over RGB channels, in 8-bit units
};

ImageDiff compareImages(const ImageRgba8& expected, const ImageRgba8& actual, int perChannel);

/// Two pictures that must be the same (a window screenshot and the headless render of its
/// view), under goldenTolerance(). On a mismatch it writes <name>.actual/.expected/.diff.png to
/// the test-output folder; `expectedWhat` names where the expected picture came from.
::testing::AssertionResult imagesMatch(const ImageRgba8& expected, const ImageRgba8& actual,
                                       const std::string& name, const std::string& expectedWhat);

/// A PNG as RGBA8 (grey and RGB files too).
ImageRgba8 readPngRgba(const std::string& path);

/// Compares `actual` with tests/golden/<name>.png under goldenTolerance(). With
/// UPDATE_GOLDEN=1 in the environment it rewrites the golden instead (and passes). On a
/// mismatch it writes <name>.actual.png and <name>.diff.png to the test-output folder.
::testing::AssertionResult matchesGolden(const ImageRgba8& actual, const std::string& name);

}  // namespace graspscope::test
