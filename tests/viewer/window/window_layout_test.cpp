// graspscope: tests/viewer/window/window_layout_test.cpp — the window's layout at the sizes people
// use (1280×720, 1600×1000) under Xvfb: every panel fits without scrolling, no panel covers
// another's button, and the picture's legends stay clear of the panels.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "io/dataset/input.h"
#include "tests/support/cli_runner.h"
#include "tests/support/image_compare.h"
#include "tests/support/shared_dataset.h"
#include "tests/support/test_paths.h"

namespace graspscope {
namespace {
namespace fs = std::filesystem;
using test::runCli;

struct Box {
  float x0, y0, x1, y1;
  bool overlaps(const Box& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
  bool contains(float x, float y) const { return x >= x0 && y >= y0 && x < x1 && y < y1; }
};

Box box(const nlohmann::json& r) {
  const float x = r[0], y = r[1], w = r[2], h = r[3];
  return {x, y, x + w, y + h};
}

/// The layout the window saves after a few frames on a dataset frame with grasps.
nlohmann::json windowLayout(const std::string& root, const fs::path& dir, int w, int h,
                            const std::string& actions = "") {
  const std::string grasps = (dir / "gt.npy").string();
  if (!fs::exists(grasps)) {
    const auto r = runCli({"-q", "labels-to-grasps", root, "--scene", "0", "--frame", "0",
                           "--camera", "kinect", "-o", grasps});
    EXPECT_EQ(r.exitCode, 0) << r.output;
  }
  const std::string layout = (dir / ("layout_" + std::to_string(w) + ".json")).string();
  const std::string replay = (dir / "replay.json").string();
  std::ofstream(replay) << R"({"version": 1, "actions": [{"wait": 3}, )" << actions
                        << R"({"wait": 3}, {"save_layout": ")" << layout
                        << R"("}, {"quit": true}]})";
  const auto r = runCli({"view", root, "--scene", "0", "--frame", "0", "--camera", "kinect",
                         "--color", "graspness", "--grasps", grasps, "--width", std::to_string(w),
                         "--height", std::to_string(h), "--replay", replay, "--hidden"},
                        {"xvfb-run", "-a", "-s", "-screen 0 1920x1200x24"});
  EXPECT_EQ(r.exitCode, 0) << r.output;
  std::ifstream in(layout);
  return nlohmann::json::parse(in);
}

const std::vector<std::string> kPanels = {"graspscope", "grasps", "inspector"};

TEST(WindowLayout, EverythingFitsAt1280x720And1600x1000) {
  const std::string root = test::sharedSyntheticDatasetCopy("window_layout");
  const fs::path dir = fs::path(root).parent_path();
  for (const auto& [w, h] : {std::pair{1280, 720}, std::pair{1600, 1000}}) {
    SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h));
    const nlohmann::json j = windowLayout(root, dir, w, h);
    const Box image{0, 0, float(w), float(h)};
    std::vector<Box> panels;
    for (const std::string& name : kPanels) {
      const auto it = std::find_if(j["panels"].begin(), j["panels"].end(),
                                   [&](const auto& p) { return p["name"] == name; });
      ASSERT_NE(it, j["panels"].end()) << name;
      const Box b = box((*it)["rect"]);
      EXPECT_FALSE((*it)["scrolls"].get<bool>()) << name << " needs scrolling";
      EXPECT_TRUE(b.x0 >= 0 && b.y0 >= 0 && b.x1 <= w && b.y1 <= h) << name << " leaves the window";
      for (const Box& other : panels)
        EXPECT_FALSE(b.overlaps(other)) << name << " overlaps another panel";
      panels.push_back(b);
    }
    // Every named button is inside exactly one panel, and inside the window.
    ASSERT_GE(j["buttons"].size(), 6u);
    for (const auto& [name, r] : j["buttons"].items()) {
      const Box b = box(r);
      const float cx = 0.5f * (b.x0 + b.x1), cy = 0.5f * (b.y0 + b.y1);
      EXPECT_TRUE(b.x1 <= w && b.y1 <= h) << name << " is off the window";
      const auto holders = std::count_if(panels.begin(), panels.end(),
                                         [&](const Box& p) { return p.contains(cx, cy); });
      EXPECT_EQ(holders, 1) << name;
      bool clipped = true;
      for (const Box& p : panels)
        if (p.contains(b.x0, b.y0) && p.contains(b.x1 - 1, b.y1 - 1)) clipped = false;
      EXPECT_FALSE(clipped) << name << " is cut off by its panel's edge";
    }
    // The graspness and grasp-score legends are drawn, inside the picture, under no panel.
    ASSERT_GE(j["legends"].size(), 2u);
    for (const auto& r : j["legends"]) {
      const Box b = box(r);
      EXPECT_TRUE(b.x0 >= 0 && b.y0 >= 0 && b.x1 <= w && b.y1 <= h);
      for (const Box& p : panels)
        EXPECT_FALSE(b.overlaps(p)) << "a legend hides under a panel";
      (void)image;
    }
  }
}

TEST(WindowLayout, TheGraspInspectorsVerdictButtonsAreInViewAt1280x720) {
  // The inspector sits under the grasp list: with a grasp inspected its Good/Bad buttons come
  // before the details, so they are on screen however long the details are.
  const std::string root = test::sharedSyntheticDatasetCopy("window_layout_inspector");
  const nlohmann::json j =
      windowLayout(root, fs::path(root).parent_path(), 1280, 720, R"({"set": {"grasp": 0}}, )");
  Box inspector{0, 0, 0, 0};
  for (const auto& p : j["panels"])
    if (p["name"] == "inspector") inspector = box(p["rect"]);
  ASSERT_GT(inspector.y1, inspector.y0);
  for (const char* name : {"good (G)", "bad (X)"}) {
    ASSERT_TRUE(j["buttons"].contains(name)) << name;
    const Box b = box(j["buttons"][name]);
    EXPECT_TRUE(inspector.contains(b.x0, b.y0) && inspector.contains(b.x1 - 1, b.y1 - 1))
        << name << " is outside the inspector or below the fold";
    EXPECT_LE(b.y1, 720.f) << name;
  }
}

TEST(WindowLayout, ATinyWindowReportsThePanelThatScrolls) {
  // The "scrolls" flag the test above relies on is real: at 640×360 the left panel cannot
  // show all of its controls.
  const std::string root = test::sharedSyntheticDatasetCopy("window_layout_small");
  const nlohmann::json j = windowLayout(root, fs::path(root).parent_path(), 640, 360);
  bool leftScrolls = false;
  for (const auto& p : j["panels"])
    if (p["name"] == "graspscope") leftScrolls = p["scrolls"].get<bool>();
  EXPECT_TRUE(leftScrolls);
}

TEST(WindowLayout, TheOpeningSensorViewFramesTheSceneBetweenThePanels) {
  GRASPSCOPE_REQUIRE_REAL_FRAME();
  // The real frame's cloud spans the whole 1280 x 720 sensor view, so its sides would lie under
  // the panels: the window opens zoomed out just enough, between them, and R comes back to that
  // view; S still gives the exact sensor view.
  const fs::path dir = test::freshOutputDir("window_opening_view");
  const std::string layout = (dir / "layout.json").string();
  const auto view = [&](const char* name) { return (dir / name).string(); };
  const std::string replay = (dir / "replay.json").string();
  std::ofstream(replay) << R"({"version": 1, "actions": [{"wait": 4}, {"save_layout": ")" << layout
                        << R"("}, {"save_view": ")" << view("first.json")
                        << R"("}, {"drag": {"from": [600, 400], "to": [700, 380], "steps": 4}},)"
                        << R"( {"key": "reset_camera"}, {"wait": 2}, {"save_view": ")"
                        << view("reset.json") << R"("}, {"key": "sensor_view"}, {"wait": 2},)"
                        << R"( {"save_view": ")" << view("sensor.json")
                        << R"("}, {"quit": true}]})";
  const auto r = runCli({"view", test::realFrameDir().string(), "--width", "1280", "--height",
                         "720", "--replay", replay, "--hidden"},
                        {"xvfb-run", "-a", "-s", "-screen 0 1920x1200x24"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  std::ifstream in(layout);
  const nlohmann::json j = nlohmann::json::parse(in);
  float left = 0, right = 1280;
  for (const auto& p : j["panels"]) {
    const Box b = box(p["rect"]);
    if (b.x0 < 640)
      left = std::max(left, b.x1);
    else
      right = std::min(right, b.x0);
  }
  const auto intrinsicsOf = [](const std::string& path) {
    std::ifstream f(path);
    return nlohmann::json::parse(f).at("intrinsics");
  };
  const nlohmann::json opening = intrinsicsOf(view("first.json")),
                       sensor = intrinsicsOf(view("sensor.json"));
  const double fx = opening.at("fx"), cx = opening.at("cx");
  const double fx0 = sensor.at("fx"), cx0 = sensor.at("cx");
  EXPECT_LT(fx, fx0) << "the opening view is zoomed out from the sensor's";
  (void)cx0;
  // Every point of the frame's cloud (camera frame: the sensor's eye at the origin) projects
  // into the room between the panels.
  const io::LoadedInput frame = io::loadInput(test::realFrameDir().string(), {});
  double lo = 1e9, hi = -1e9;
  for (const auto& p : frame.cloud.positions) {
    const double u = fx * p.x() / p.z() + cx;
    lo = std::min(lo, u);
    hi = std::max(hi, u);
  }
  EXPECT_GE(lo, left - 1.0);
  EXPECT_LE(hi, right + 1.0);
  EXPECT_EQ(intrinsicsOf(view("reset.json")), opening) << "R must restore the opening view";
}

TEST(WindowLayout, PanelsShowOnFramesThatRedrawTheSceneAsOnCachedOnes) {
  // A frame that redraws the scene (the first still one after a drag) and a frame at rest (the
  // cached scene) must show the same panels: the cache copy must not take the panels' target.
  const std::string root = test::sharedSyntheticDatasetCopy("window_panels_redraw");
  const fs::path dir = fs::path(root).parent_path();
  const std::string replay = (dir / "replay.json").string();
  const std::string redraw = (dir / "redraw.png").string(), rest = (dir / "rest.png").string();
  // After a drag the first still frame draws every point again (the drag drew a subset).
  std::ofstream(replay)
      << R"({"version": 1, "actions": [{"wait": 3},)"
      << R"( {"drag": {"from": [600, 400], "to": [700, 380], "steps": 4}}, {"screenshot": ")"
      << redraw << R"("}, {"wait": 3}, {"screenshot": ")" << rest << R"("}, {"quit": true}]})";
  const auto r =
      runCli({"view", root, "--width", "1280", "--height", "720", "--replay", replay, "--hidden"},
             {"xvfb-run", "-a", "-s", "-screen 0 1920x1200x24"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const ImageRgba8 a = test::readPngRgba(redraw), b = test::readPngRgba(rest);
  ASSERT_EQ(a.width, b.width);
  std::size_t differ = 0;
  for (int y = 10; y < 200; ++y)
    for (int x = 10; x < 300; ++x)
      for (int c = 0; c < 3; ++c) {
        const std::size_t k = 4 * (std::size_t(y) * std::size_t(a.width) + std::size_t(x)) + c;
        differ += a.pixels[k] != b.pixels[k] ? 1 : 0;
      }
  // Only the panel's own "N ms/frame" digits may differ (a few hundred values, wherever the
  // title's wrap puts that line); a panel missing from one picture differs almost everywhere.
  EXPECT_LT(differ, 190u * 290u * 3u / 20u)
      << "the redrawn frame's panels differ from the cached frame's";
}

}  // namespace
}  // namespace graspscope
