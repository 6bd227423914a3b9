// graspscope: tests/io/formats/replay_script_test.cpp — replay files, display settings JSON, view
// states with frames and selections, histograms.
#include <gtest/gtest.h>

#include "engine/core/error.h"
#include "engine/scene/histogram.h"
#include "io/formats/replay_script.h"
#include "io/formats/view_spec_json.h"
#include "tests/app/controller/viewer_fixture.h"

namespace graspscope {
namespace {

std::string errorOf(const std::string& text) {
  try {
    io::parseReplayScript(text, "r.json");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(ReplayScript, ParsesEveryAction) {
  const auto a = io::parseReplayScript(R"({"version": 1, "actions": [
    {"set": {"color": "graspness", "nms": true, "top": 10}},
    {"click": [10, 20]}, {"double_click": [10, 20]}, {"move": [1, 2]},
    {"drag": {"from": [0, 0], "to": [10, 0], "steps": 5, "button": "right"}},
    {"scroll": {"at": [5, 5], "steps": -1.5}}, {"key": "next_frame"},
    {"tool": {"name": "paint", "label": "not_graspable", "radius": 9}}, {"tool": "inspect"},
    {"verdict": {"verdict": "bad", "reason": "collides_with_table", "note": "n"}},
    {"choose_view": 17}, {"frame": 1}, {"camera": "realsense"}, {"navigation": "arcball"},
    {"ui": false}, {"save_view": "v.json"}, {"screenshot": "s.png"}, {"export_grasps": true},
    {"export_labels": true}, {"undo": true}, {"redo": true}, {"wait": 3}, {"quit": true}]})",
                                       "r.json");
  ASSERT_EQ(a.size(), 23u);
  using K = io::ReplayAction::Kind;
  EXPECT_EQ(a[0].kind, K::Set);
  EXPECT_EQ(a[0].display.get(&PictureSettings::color), "graspness");
  EXPECT_EQ(a[0].display.get(&PictureSettings::top), 10u);
  EXPECT_EQ(a[1].events.size(), 3u);  // move, press, release
  EXPECT_EQ(a[2].events.size(), 6u);
  EXPECT_LT(a[2].events[5].time - a[2].events[0].time, 0.35);  // close enough for a double click
  EXPECT_EQ(a[4].events.size(), 8u);                           // move, press, 5 moves, release
  EXPECT_EQ(a[4].events[1].button, MouseButton::Right);
  EXPECT_DOUBLE_EQ(a[5].events[1].scrollSteps, -1.5);
  EXPECT_EQ(a[6].events[0].key, ViewerKey::NextFrame);
  EXPECT_TRUE(a[7].paint);
  EXPECT_EQ(a[7].label, PointLabel::NotGraspable);
  EXPECT_FLOAT_EQ(a[7].radius, 9.f);
  EXPECT_EQ(a[9].reason, BadReason::CollidesWithTable);
  EXPECT_EQ(a[10].number, 17);
  EXPECT_EQ(a[13].navigation, NavigationStyle::Arcball);
  EXPECT_FALSE(a[14].flag);
  EXPECT_EQ(a[16].text, "s.png");
  EXPECT_EQ(a[19].events[0].key, ViewerKey::Undo);
  EXPECT_EQ(a[22].kind, K::Quit);
}

TEST(ReplayScript, ErrorsNameTheFileAndTheAction) {
  EXPECT_NE(errorOf("{").find("r.json"), std::string::npos);
  EXPECT_NE(errorOf(R"({"actions": [{"jump": 1}]})").find("action 0: unknown action 'jump'"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"actions": [{"wait": 1}, {"click": [1]}]})").find("action 1: a pixel"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"actions": [{"key": "fly"}]})").find("unknown key 'fly'"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"actions": [{"set": {"colour": "rgb"}}]})")
                .find("unknown display setting 'colour'"),
            std::string::npos);
  EXPECT_NE(
      errorOf(R"({"actions": [{"verdict": {"verdict": "maybe"}}]})").find("good, bad or unset"),
      std::string::npos);
  EXPECT_NE(errorOf(R"({"actions": [{"click": [1, 2], "wait": 1}]})").find("one key"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"version": 2, "actions": []})").find("version"), std::string::npos);
}

TEST(ViewStateJson, RoundTripsEverySection) {
  ViewState s;
  s.camera.eye = {0.1, 0.2, 0.3};
  s.camera.width = 800;
  s.camera.height = 600;
  s.display.set(&PictureSettings::color, "graspness");
  s.display.set(&PictureSettings::colormap, "turbo");
  s.display.set(&PictureSettings::range, ValueRange{0.1f, 0.9f});
  s.display.set(&PictureSettings::pointSize, 3.f);
  s.display.set(&PictureSettings::legend, false);
  s.display.set(&PictureSettings::hideBackground, true);
  s.display.set(&PictureSettings::background, Eigen::Vector3f(1, 1, 1));
  s.display.set(&PictureSettings::nms, true);
  s.display.set(&PictureSettings::collision, true);
  s.display.set(&PictureSettings::showCollided, false);
  s.display.set(&PictureSettings::top, 20);
  s.display.set(&PictureSettings::minScore, 0.25);
  s.display.set(&PictureSettings::landscapeAt, Eigen::Vector3f(0.01f, -0.02f, 0.6f));
  s.display.set(&PictureSettings::inspectGrasp, 42);
  s.display.set(&PictureSettings::perObject, 3);
  s.display.set(&PictureSettings::graspColormap, "turbo");
  s.display.set(&PictureSettings::graspRange, ValueRange{0.f, 1.f});
  s.display.set(&PictureSettings::graspColor, "friction");
  s.display.set(&PictureSettings::verdictFilter, "collision");
  s.display.set(&PictureSettings::compareRun, "b");
  ASSERT_EQ(s.display.keys().size(), displaySettings().size()) << "a row this test leaves out";
  s.frame = FrameRef{3, 17, "realsense"};
  EXPECT_EQ(io::viewStateFromJson(io::viewStateToJson(s), "s.json"), s);
  // A plain view spec is a view state with nothing else set.
  const ViewState plain = io::viewStateFromJson(io::viewSpecToJson(s.camera), "p.json");
  EXPECT_EQ(plain.camera, s.camera);
  EXPECT_EQ(plain.display, DisplayState{});
  EXPECT_FALSE(plain.frame.has_value());
}

TEST(ViewStateJson, RefusesMalformedSections) {
  const auto fails = [](const std::string& extra, const std::string& part) {
    try {
      io::viewStateFromJson(R"({"width": 10, "height": 10, )" + extra + "}", "s.json");
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("s.json"), std::string::npos) << e.what();
      return;
    }
    ADD_FAILURE() << extra;
  };
  fails(R"("display": {"range": [0, "x"]})", "range");
  fails(R"("display": {"color": 3})", "color");
  fails(R"("selection": {"landscape_at": [1, 2]})", "landscape_at");
  fails(R"("frame": {"scene": 1})", "frame");
  fails(R"("grasps": 5)", "grasps");
}

TEST(Histogram, CountsBinsClipsAndMasks) {
  const std::vector<float> v = {0.f, 0.1f, 0.5f, 0.99f, 1.f, -1.f, 2.f, NAN};
  const Histogram h = makeHistogram(v, {0.f, 1.f}, 4);
  ASSERT_EQ(h.counts.size(), 4u);
  EXPECT_EQ(h.counts[0], 3u);  // 0, 0.1 and the clipped -1
  EXPECT_EQ(h.counts[2], 1u);
  EXPECT_EQ(h.counts[3], 3u);  // 0.99, the top edge 1 and the clipped 2
  EXPECT_EQ(h.below, 1u);
  EXPECT_EQ(h.above, 1u);
  const std::vector<std::uint8_t> mask = {1, 0, 0, 0, 0, 0, 0, 1};
  const Histogram m = makeHistogram(v, {0.f, 1.f}, 4, &mask);
  EXPECT_EQ(m.counts[0], 1u);
  EXPECT_EQ(m.counts[3], 0u);
}

class ReplayThroughController : public test::ViewerDataset {};

TEST_F(ReplayThroughController, AScriptDrivesTheControllerLikeAPerson) {
  const std::string root = freshRoot("replay");
  app::ViewerOptions o = options(root);
  const std::string view = root + "/replayed_view.json";
  // Click the image centre twice a second apart (two clicks, not a double click), switch the
  // colouring, save the view.
  o.replay = io::parseReplayScript(
      R"({"actions": [{"set": {"color": "label", "top": 5}}, {"click": [320, 200]},
      {"set": {"color": "graspness"}}, {"save_view": ")" +
          view + R"("}, {"quit": true}]})",
      "t.json");
  app::ViewerController c(o);
  // A window without panels: each frame feeds the scripted event it is given, then updates.
  for (int frame = 0; frame < 40 && !c.wantsQuit(); ++frame) {
    if (const auto e = c.scriptedInput()) c.handle(*e);
    c.update();
  }
  EXPECT_TRUE(c.wantsQuit());
  EXPECT_TRUE(c.model().seed.has_value() || c.model().grasp.has_value());
  const ViewState s = io::readViewState(view);
  EXPECT_EQ(s.display.get(&PictureSettings::color), "graspness");
  EXPECT_EQ(s.display.get(&PictureSettings::top), 5u);
}

}  // namespace
}  // namespace graspscope
