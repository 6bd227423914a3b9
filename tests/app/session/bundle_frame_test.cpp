// graspscope: tests/app/session/bundle_frame_test.cpp — a prediction bundle is shown only with the
// frame its points were sampled from; one of another frame, camera or cloud is refused (exit 1)
// with how far its points lie from the frame's.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <random>

#include "engine/core/log.h"
#include "io/dataset/input.h"
#include "io/dataset/synthetic_dataset.h"
#include "io/formats/prediction_bundle.h"
#include "tests/support/cli_runner.h"
#include "tests/support/test_paths.h"

namespace graspscope {
namespace {
namespace fs = std::filesystem;
using test::runCli;
using test::says;

/// Two frames of one scene seen by both cameras, without labels (the check needs only clouds).
const std::string& twoCameraDataset() {
  static const std::string root = [] {
    // ctest runs every test in its own process, in parallel: one folder per process, or one
    // test's fresh copy deletes the frames another is reading.
    const fs::path dir = test::freshOutputDir("bundle_frame_dataset_" + std::to_string(::getpid()));
    io::SynthOptions o;
    o.out = (dir / "ds").string();
    o.frames = 2;
    o.minObjects = o.maxObjects = 3;
    o.libraryModels = 3;
    o.labelsWanted = false;
    o.seed = 11;
    Log::setLevel(LogLevel::Quiet);
    io::generateSyntheticDataset(o);
    return o.out;
  }();
  return root;
}

/// A bundle as GSNet dumps one: `count` points drawn from the frame's cloud, a graspness each.
io::PredictionBundle bundleOfFrame(int frame, const std::string& camera, std::size_t count) {
  io::InputOptions in;
  in.frame = frame;
  in.camera = camera;
  const io::LoadedInput loaded = io::loadInput(twoCameraDataset(), in);
  std::mt19937 rng(7);
  std::uniform_int_distribution<std::size_t> pick(0, loaded.cloud.size() - 1);
  io::PredictionBundle b;
  for (std::size_t i = 0; i < count; ++i) {
    b.points.push_back(loaded.cloud.positions[pick(rng)]);
    b.graspness.push_back(0.1f * float(i % 10));
  }
  return b;
}

test::CliResult renderWith(const fs::path& bundle, const fs::path& out) {
  return runCli({"render", twoCameraDataset(), "--scene", "0", "--frame", "0", "--camera", "kinect",
                 "--bundle", bundle.string(), "--color", "graspness_pred", "--width", "160",
                 "--height", "120", "-o", out.string()});
}

void expectRefused(const fs::path& bundle, const fs::path& out) {
  const test::CliResult r = renderWith(bundle, out);
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_TRUE(says(r, bundle.string() + ": its points are not those of")) << r.output;
  EXPECT_TRUE(says(r, "median distance")) << r.output;
  EXPECT_TRUE(says(r, "max ")) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(BundleOfFrame, ABundleOfTheFrameShownIsAccepted) {
  const fs::path dir = test::freshOutputDir("bundle_same_frame");
  io::writePredictionBundle((dir / "b.npz").string(), bundleOfFrame(0, "kinect", 15000));
  const test::CliResult r = renderWith(dir / "b.npz", dir / "o.png");
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir / "o.png"));
}

TEST(BundleOfFrame, BundlesOfAnotherFrameCameraOrCloudAreRefused) {
  const fs::path dir = test::freshOutputDir("bundle_other_frame");
  io::writePredictionBundle((dir / "frame1.npz").string(), bundleOfFrame(1, "kinect", 15000));
  io::writePredictionBundle((dir / "realsense.npz").string(), bundleOfFrame(0, "realsense", 15000));
  io::PredictionBundle unrelated;
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-0.3f, 0.3f);
  for (int i = 0; i < 5000; ++i)
    unrelated.points.emplace_back(u(rng), u(rng), 0.6f + u(rng));
  io::writePredictionBundle((dir / "unrelated.npz").string(), unrelated);
  // The frame's own points, 3 mm off: a bundle of a shifted or re-projected cloud.
  io::PredictionBundle shifted = bundleOfFrame(0, "kinect", 15000);
  for (auto& p : shifted.points)
    p.x() += 0.003f;
  io::writePredictionBundle((dir / "shifted.npz").string(), shifted);
  for (const char* name : {"frame1", "realsense", "unrelated", "shifted"}) {
    SCOPED_TRACE(name);
    expectRefused(dir / (std::string(name) + ".npz"), dir / (std::string(name) + ".png"));
  }
}

TEST(BundleOfFrame, TheWindowRefusesItToo) {
  // view loads through the same session as render: the refusal comes before the window opens.
  ASSERT_EQ(std::system("command -v xvfb-run > /dev/null"), 0)
      << "xvfb-run is missing: scripts/setup.sh installs xvfb";
  const fs::path dir = test::freshOutputDir("bundle_view_refused");
  io::writePredictionBundle((dir / "frame1.npz").string(), bundleOfFrame(1, "kinect", 4000));
  const test::CliResult r = runCli({"view", twoCameraDataset(), "--scene", "0", "--frame", "0",
                                    "--bundle", (dir / "frame1.npz").string()},
                                   {"xvfb-run", "-a", "-s", "-screen 0 1024x768x24"});
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_TRUE(says(r, "its points are not those of")) << r.output;
}

TEST(BundleOfFrame, TheReferenceGsnetBundleOfTheRealFrameIsAccepted) {
  GRASPSCOPE_REQUIRE_REAL_FRAME();
  GRASPSCOPE_REQUIRE_FIXTURES();
  const fs::path dir = test::freshOutputDir("bundle_real_frame");
  const fs::path bundle = test::fixturesDir() / "gsnet_reference" / "expected_end_points.npz";
  const test::CliResult r =
      runCli({"render", test::realFrameDir().string(), "--bundle", bundle.string(), "--color",
              "objectness", "--width", "320", "--height", "180", "-o", (dir / "o.png").string()});
  EXPECT_EQ(r.exitCode, 0) << r.output;
}

}  // namespace
}  // namespace graspscope
