// graspscope: tests/support/test_paths.h
#pragma once

#include <filesystem>
#include <string>

namespace graspscope::test {

/// ../shared (the real GraspNet frame and reference fixtures).
std::filesystem::path sharedDir();
/// ../shared/data/graspnet-baseline.
std::filesystem::path realFrameDir();
/// The real frame's label image (../shared/data/anygrasp_sdk/seg_mask.png).
std::filesystem::path realLabelPath();
/// ../shared/data/fixtures (outputs of the reference implementations).
std::filesystem::path fixturesDir();
/// True when the fixtures are present.
bool haveFixtures();

/// tests/golden in the source tree.
std::filesystem::path goldenDir();
/// A fresh, empty folder for one test under the build tree's test-output/.
std::filesystem::path freshOutputDir(const std::string& name);
/// build/bin/graspscope.
std::filesystem::path cliBinary();

/// True when ../shared holds the real frame; tests that need it skip with a message otherwise.
bool haveRealFrame();

}  // namespace graspscope::test

/// Skips the current test (with the reason) when the shared real frame is absent.
#define GRASPSCOPE_REQUIRE_REAL_FRAME()                                         \
  do {                                                                          \
    if (!::graspscope::test::haveRealFrame())                                   \
      GTEST_SKIP() << "no real frame at " << ::graspscope::test::realFrameDir() \
                   << " (../shared is not beside the checkout)";                \
  } while (0)

/// Skips the current test when the reference fixtures are absent.
#define GRASPSCOPE_REQUIRE_FIXTURES()                                                   \
  do {                                                                                  \
    if (!::graspscope::test::haveFixtures())                                            \
      GTEST_SKIP() << "no reference fixtures at " << ::graspscope::test::fixturesDir(); \
  } while (0)
