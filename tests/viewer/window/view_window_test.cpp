// graspscope: tests/viewer/window/view_window_test.cpp — `graspscope view` under Xvfb: a replay
// picks a seed and toggles fields, the window's screenshot is compared with `render --view` of the
// view it saved; and without a display the verb points to `render`.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "engine/camera/view_spec.h"
#include "io/dataset/input.h"
#include "io/formats/view_spec_json.h"
#include "tests/support/cli_runner.h"
#include "tests/support/image_compare.h"
#include "tests/support/test_paths.h"

namespace graspscope {
namespace {
namespace fs = std::filesystem;
using test::runCli;

const std::vector<std::string> kXvfb = {"xvfb-run", "-a", "-s", "-screen 0 1024x768x24"};

// Pixel of the object point nearest the picture's centre in a 640×360 sensor view.
Eigen::Vector2d objectPixel(const std::string& root) {
  io::InputOptions o;
  const io::LoadedInput in = io::loadInput(root, o);
  const ViewSpec view = resizeView(sensorView(in.frame->intrinsics), 640, 360);
  const ScalarField* label = in.cloud.field("label");
  Eigen::Vector2d best(320, 180);
  double bestD = 1e30;
  for (std::size_t i = 0; i < in.cloud.size(); i += 7) {
    if (label->values[i] <= 0) continue;
    const auto p = projectToPixel(view, in.cloud.positions[i].cast<double>());
    if (p && (*p - Eigen::Vector2d(320, 180)).norm() < bestD) {
      bestD = (*p - Eigen::Vector2d(320, 180)).norm();
      best = *p;
    }
  }
  return best;
}

TEST(ViewWindow, ScreenshotEqualsTheHeadlessRenderOfTheSavedView) {
  ASSERT_EQ(std::system("command -v xvfb-run > /dev/null"), 0)
      << "xvfb-run is missing: scripts/setup.sh installs xvfb";
  const fs::path dir = test::freshOutputDir("view_window");
  const std::string root = (dir / "ds").string();
  ASSERT_EQ(runCli({"-q", "synth", "--out", root, "--frames", "1", "--objects", "5:5", "--camera",
                    "kinect", "--models", "9", "--label-spacing", "0.02", "--seed", "4"})
                .exitCode,
            0);
  const Eigen::Vector2d at = objectPixel(root);
  const std::string view = (dir / "view.json").string(), shot = (dir / "window.png").string(),
                    ui = (dir / "ui.png").string(), replay = (dir / "replay.json").string();
  // The click goes through the panels as a person's would: hide them so the scene takes it.
  std::ofstream(replay) << R"({"version": 1, "actions": [
    {"set": {"color": "label"}},
    {"ui": false},
    {"click": [)" << at.x()
                        << ", " << at.y() << R"(]},
    {"ui": true},
    {"set": {"color": "graspness", "colormap": "turbo"}},
    {"wait": 1},
    {"screenshot": ")" << ui
                        << R"("},
    {"ui": false},
    {"save_view": ")" << view
                        << R"("},
    {"screenshot": ")" << shot
                        << R"("},
    {"quit": true}]})";
  const auto r = runCli(
      {"view", root, "--width", "640", "--height", "360", "--replay", replay, "--hidden"}, kXvfb);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const ViewState state = io::readViewState(view);
  EXPECT_EQ(state.display.get(&PictureSettings::color), "graspness");
  ASSERT_TRUE(state.display.get(&PictureSettings::landscapeAt).has_value())
      << "the click picked no seed:\n"
      << r.output;
  ASSERT_TRUE(state.frame.has_value());

  const std::string headless = (dir / "headless.png").string();
  const auto h = runCli({"-q", "render", root, "--view", view, "-o", headless});
  ASSERT_EQ(h.exitCode, 0) << h.output;
  const ImageRgba8 window = test::readPngRgba(shot);
  EXPECT_TRUE(test::imagesMatch(test::readPngRgba(headless), window, "view_window_screenshot",
                                "graspscope render --view " + view));
  // With the panels shown the window differs where they are, and only there it may.
  const test::ImageDiff panels =
      test::compareImages(window, test::readPngRgba(ui), test::goldenTolerance().perChannel);
  EXPECT_GT(panels.failedPixels, 640u * 360u / 10);
}

TEST(ViewWindow, WithoutADisplayItPointsToRender) {
  const auto r =
      runCli({"view", "builtin:tabletop"}, {"env", "-u", "DISPLAY", "-u", "WAYLAND_DISPLAY"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("no display"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("graspscope render"), std::string::npos) << r.output;
}

TEST(ViewWindow, BadReplayFileIsRefusedBeforeTheWindowOpens) {
  const fs::path dir = test::freshOutputDir("view_bad_replay");
  const std::string replay = (dir / "r.json").string();
  std::ofstream(replay) << R"({"actions": [{"click": "here"}]})";
  const auto r = runCli({"view", "builtin:tabletop", "--replay", replay}, kXvfb);
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("r.json"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("action 0"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace graspscope
