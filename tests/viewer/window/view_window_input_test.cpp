// graspscope: tests/viewer/window/view_window_input_test.cpp — the window's input under Xvfb: it
// opens with the README's overlay defaults (NMS on), a real X click (XTest, through xdotool) on a
// panel button presses the button, and a replay's click on the same button does too, because
// a replay goes through the window's own input path.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "io/formats/view_spec_json.h"
#include "tests/support/cli_runner.h"
#include "tests/support/test_paths.h"

namespace graspscope {
namespace {
namespace fs = std::filesystem;
using test::runCli;

const std::vector<std::string> kXvfb = {"xvfb-run", "-a", "-s", "-screen 0 1280x800x24"};

// One synthetic scene of `frames` frames, made once per test directory.
std::string dataset(const fs::path& dir, int frames = 1) {
  const std::string root = (dir / "ds").string();
  const auto r =
      runCli({"-q", "synth", "--out", root, "--frames", std::to_string(frames), "--objects", "3:3",
              "--camera", "kinect", "--models", "5", "--label-spacing", "0.03", "--seed", "5"});
  EXPECT_EQ(r.exitCode, 0) << r.output;
  return root;
}

std::string writeReplay(const fs::path& dir, const std::string& name, const std::string& actions) {
  const std::string path = (dir / name).string();
  std::ofstream(path) << R"({"version": 1, "actions": [)" << actions << "]}";
  return path;
}

// The centre of a named button in a layout written by the replay's "save_layout".
std::pair<int, int> buttonCentre(const std::string& layout, const std::string& name) {
  std::ifstream in(layout);
  const nlohmann::json j = nlohmann::json::parse(in);
  const auto& r = j.at("buttons").at(name);
  return {int(r[0].get<float>() + r[2].get<float>() / 2),
          int(r[1].get<float>() + r[3].get<float>() / 2)};
}

TEST(ViewWindowInput, OpensWithNmsOnLikeTheReadmeOverlay) {
  const fs::path dir = test::freshOutputDir("view_nms_default");
  const std::string root = dataset(dir);
  for (const bool off : {false, true}) {
    const std::string view = (dir / (off ? "off.json" : "on.json")).string();
    const std::string replay =
        writeReplay(dir, "r.json", R"({"save_view": ")" + view + R"("}, {"quit": true})");
    std::vector<std::string> args = {"view", root,       "--width", "640",     "--height",
                                     "360",  "--replay", replay,    "--hidden"};
    if (off) args.push_back("--no-nms");
    const auto r = runCli(args, kXvfb);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_EQ(io::readViewState(view).display.get(&PictureSettings::nms), !off);
  }
}

TEST(ViewWindowInput, AReplayClickOnAPanelButtonPressesIt) {
  const fs::path dir = test::freshOutputDir("view_replay_button");
  const std::string root = dataset(dir);
  const std::string layout = (dir / "layout.json").string();
  auto r =
      runCli({"view", root, "--replay",
              writeReplay(dir, "a.json",
                          R"({"wait": 2}, {"save_layout": ")" + layout + R"("}, {"quit": true})"),
              "--hidden"},
             kXvfb);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const auto [x, y] = buttonCentre(layout, "save view JSON");
  // The button writes view.json into the working directory; a click that went to the scene
  // would inspect the point behind the panel instead.
  const std::string script = (dir / "in_dir.sh").string();
  std::ofstream(script) << "cd '" << dir.string() << "' && exec \"$@\"\n";
  fs::remove(dir / "view.json");
  r = runCli({"view", root, "--replay",
              writeReplay(dir, "b.json",
                          "{\"click\": [" + std::to_string(x) + ", " + std::to_string(y) +
                              "]}, {\"wait\": 2}, {\"quit\": true}"),
              "--hidden"},
             {"xvfb-run", "-a", "-s", "-screen 0 1280x800x24", "bash", script});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  ASSERT_TRUE(fs::exists(dir / "view.json")) << "the replayed click did not press the button\n"
                                             << r.output;
  EXPECT_FALSE(
      io::readViewState((dir / "view.json").string()).display.get(&PictureSettings::landscapeAt))
      << "the click also picked the point behind the panel";
}

TEST(ViewWindowInput, ARealXClickOnAPanelButtonPressesIt) {
  ASSERT_EQ(std::system("command -v xdotool > /dev/null"), 0)
      << "xdotool is missing: scripts/setup.sh installs it";
  const fs::path dir = test::freshOutputDir("view_x_button");
  const std::string root = dataset(dir);
  const std::string layout = (dir / "layout.json").string();
  // The window runs on until Ctrl+Q: the replay only says where the button is. xdotool then
  // moves the X pointer and clicks with XTest, as a person's mouse would.
  const std::string replay =
      writeReplay(dir, "r.json", R"({"wait": 2}, {"save_layout": ")" + layout + R"("})");
  const std::string script = (dir / "x_click.sh").string();
  std::ofstream(script) << "set -u\ncd '" << dir.string() << "'\n"
                        << "\"$@\" & app=$!\n"
                        << "for i in $(seq 600); do [ -s '" << layout
                        << "' ] && break; sleep 0.1; done\n"
                        << "win=$(xdotool search --sync --name graspscope | head -1)\n"
                        << "xdotool windowactivate --sync $win 2>/dev/null || true\n"
                        << "read x y < <(python3 -c \"import json; r=json.load(open('" << layout
                        << "'))['buttons']['save view JSON']; print(int(r[0]+r[2]/2), "
                           "int(r[1]+r[3]/2))\")\n"
                        << "xdotool mousemove --window $win $x $y; sleep 0.5\n"
                        << "xdotool click 1\n"
                        << "for i in $(seq 300); do [ -s view.json ] && break; sleep 0.1; done\n"
                        << "xdotool windowfocus --sync $win 2>/dev/null; xdotool key ctrl+q\n"
                        << "for i in $(seq 100); do kill -0 $app 2>/dev/null || break; sleep 0.1; "
                           "done\n"
                        << "kill $app 2>/dev/null; wait $app; [ -s view.json ]\n";
  const auto r = runCli({"view", root, "--replay", replay},
                        {"xvfb-run", "-a", "-s", "-screen 0 1280x800x24", "bash", script});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir / "view.json")) << "the X click did not press the button\n"
                                             << r.output;
}

TEST(ViewWindowInput, AShortcutWorksBeforeAnyClick) {
  // The window opens with a panel focused; its keys must still reach the scene.
  const fs::path dir = test::freshOutputDir("view_key_first");
  const std::string root = dataset(dir, 2);
  const std::string view = (dir / "v.json").string();
  const auto r = runCli({"view", root, "--hidden", "--replay",
                         writeReplay(dir, "k.json",
                                     R"({"wait": 3}, {"key": "next_frame"}, {"wait": 2},
                                        {"save_view": ")" +
                                         view + R"("}, {"quit": true})")},
                        kXvfb);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const ViewState v = io::readViewState(view);
  ASSERT_TRUE(v.frame);
  EXPECT_EQ(v.frame->frame, 1) << "next_frame did nothing before a click\n" << r.output;
}

TEST(ViewWindowInput, RealXKeysWorkAfterAPanelClick) {
  ASSERT_EQ(std::system("command -v xdotool > /dev/null"), 0)
      << "xdotool is missing: scripts/setup.sh installs it";
  const fs::path dir = test::freshOutputDir("view_x_key_after_click");
  const std::string root = dataset(dir, 2);
  const std::string layout = (dir / "layout.json").string();
  const std::string replay =
      writeReplay(dir, "r.json", R"({"wait": 2}, {"save_layout": ")" + layout + R"("})");
  // Click "save view JSON" (the panel now has the keyboard focus), press N with XTest, click
  // the button again: the second view must be of frame 1.
  const std::string script = (dir / "x_keys.sh").string();
  std::ofstream(script)
      << "set -u\ncd '" << dir.string() << "'\n"
      << "\"$@\" & app=$!\n"
      << "for i in $(seq 600); do [ -s '" << layout << "' ] && break; sleep 0.1; done\n"
      << "win=$(xdotool search --sync --name graspscope | head -1)\n"
      << "xdotool windowactivate --sync $win 2>/dev/null || true\n"
      << "read x y < <(python3 -c \"import json; r=json.load(open('" << layout
      << "'))['buttons']['save view JSON']; print(int(r[0]+r[2]/2), int(r[1]+r[3]/2))\")\n"
      << "xdotool mousemove --window $win $x $y; sleep 0.5; xdotool click 1\n"
      << "for i in $(seq 300); do [ -s view.json ] && break; sleep 0.1; done\n"
      << "mv view.json first.json; xdotool key n; sleep 1.5; xdotool click 1\n"
      << "for i in $(seq 300); do [ -s view.json ] && break; sleep 0.1; done\n"
      << "xdotool key ctrl+q\n"
      << "for i in $(seq 100); do kill -0 $app 2>/dev/null || break; sleep 0.1; done\n"
      << "kill $app 2>/dev/null; wait $app; [ -s view.json ]\n";
  const auto r = runCli({"view", root, "--replay", replay},
                        {"xvfb-run", "-a", "-s", "-screen 0 1280x800x24", "bash", script});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  ASSERT_TRUE(fs::exists(dir / "first.json")) << r.output;
  ASSERT_TRUE(fs::exists(dir / "view.json")) << r.output;
  EXPECT_EQ(io::readViewState((dir / "first.json").string()).frame->frame, 0);
  EXPECT_EQ(io::readViewState((dir / "view.json").string()).frame->frame, 1)
      << "N after a panel click did nothing\n"
      << r.output;
}

}  // namespace
}  // namespace graspscope
