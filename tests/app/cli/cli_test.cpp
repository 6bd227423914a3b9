// graspscope: tests/app/cli/cli_test.cpp — the CLI end to end on real files.
#include <gtest/gtest.h>

#include <fstream>

#include "io/formats/atomic_file.h"
#include "io/formats/npy.h"
#include "io/formats/png_io.h"
#include "io/formats/view_spec_json.h"
#include "tests/support/cli_runner.h"
#include "tests/support/frame_fixtures.h"
#include "tests/support/test_paths.h"

namespace graspscope {
namespace {
namespace fs = std::filesystem;
using test::runCli;

TEST(Cli, EveryVerbHasHelp) {
  const auto root = runCli({"--help"});
  EXPECT_EQ(root.exitCode, 0);
  for (const char* verb : {"render", "info", "nms", "collide"}) {
    EXPECT_NE(root.output.find(verb), std::string::npos) << verb;
    const auto r = runCli({verb, "--help"});
    EXPECT_EQ(r.exitCode, 0) << verb;
    EXPECT_NE(r.output.find("Options:"), std::string::npos) << r.output;
  }

  const auto render = runCli({"render", "--help"});
  for (const char* option : {"--label", "--color", "--colormap", "--range", "--view",
                             "--point-size", "--width", "--height", "--no-legend", "--output"})
    EXPECT_NE(render.output.find(option), std::string::npos) << option;
}

TEST(Cli, UnknownVerbOrMissingArgumentsFail) {
  EXPECT_NE(runCli({}).exitCode, 0);
  EXPECT_NE(runCli({"frobnicate"}).exitCode, 0);
  EXPECT_NE(runCli({"render", "builtin:tabletop"}).exitCode, 0);  // no -o
}

TEST(Cli, RendersTheBuiltinSceneAndSavesItsView) {
  const fs::path dir = test::freshOutputDir("cli_builtin");
  const auto r = runCli({"render", "builtin:tabletop", "--color", "height", "--colormap", "turbo",
                         "--width", "320", "--height", "240", "-o", (dir / "t.png").string(),
                         "--save-view", (dir / "v.json").string()});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("GL_RENDERER"), std::string::npos);
  const io::PngImage png = io::readPng((dir / "t.png").string());
  EXPECT_EQ(png.width, 320);
  EXPECT_EQ(png.height, 240);
  // The saved view renders the same picture again.
  const auto again =
      runCli({"render", "builtin:tabletop", "--color", "height", "--colormap", "turbo", "--view",
              (dir / "v.json").string(), "-o", (dir / "t2.png").string()});
  ASSERT_EQ(again.exitCode, 0) << again.output;
  EXPECT_EQ(io::readFileBytes((dir / "t.png").string()),
            io::readFileBytes((dir / "t2.png").string()));
}

TEST(Cli, RendersTheRealFrameInSensorAndOrbitViews) {
  GRASPSCOPE_REQUIRE_REAL_FRAME();
  const fs::path dir = test::freshOutputDir("cli_real");
  const auto sensor =
      runCli({"render", test::realFrameDir().string(), "-o", (dir / "s.png").string()});
  ASSERT_EQ(sensor.exitCode, 0) << sensor.output;
  EXPECT_NE(sensor.output.find("513688 points"), std::string::npos) << sensor.output;
  const io::PngImage png = io::readPng((dir / "s.png").string());
  EXPECT_EQ(png.width, 1280);
  EXPECT_EQ(png.height, 720);
  const auto orbit = runCli({"render", test::realFrameDir().string(), "--label",
                             test::realLabelPath().string(), "--view", "orbit", "--color", "label",
                             "--width", "640", "--height", "360", "-o", (dir / "o.png").string()});
  ASSERT_EQ(orbit.exitCode, 0) << orbit.output;
  const auto info = runCli({"info", test::realFrameDir().string()});
  EXPECT_NE(info.output.find("points: 513688"), std::string::npos) << info.output;
}

class CliBrokenFrame : public ::testing::TestWithParam<test::FrameDefect> {};

TEST_P(CliBrokenFrame, FailsWithAClearMessageAndKeepsTheOldOutput) {
  const test::FrameDefect& d = GetParam();
  const fs::path dir = test::freshOutputDir("cli_broken_" + d.name);
  test::writeDefectiveFrame(dir / "frame", d);
  const fs::path out = dir / "out.png";
  io::writeFileAtomic(out.string(), std::string("previous picture"));
  const auto r = runCli({"render", (dir / "frame").string(), "-o", out.string()});
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("graspscope: error: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(test::defectPath(dir / "frame", d).string()), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find(d.messagePart), std::string::npos) << r.output;
  EXPECT_EQ(io::readFileBytes(out.string()),
            (std::vector<std::uint8_t>{'p', 'r', 'e', 'v', 'i', 'o', 'u', 's', ' ', 'p', 'i', 'c',
                                       't', 'u', 'r', 'e'}));
}

INSTANTIATE_TEST_SUITE_P(AllDefects, CliBrokenFrame, ::testing::ValuesIn(test::allFrameDefects()),
                         [](const auto& info) { return info.param.name; });

TEST(Cli, BadCloudsAndOptionsAreRefusedClearly) {
  const fs::path dir = test::freshOutputDir("cli_bad_clouds");
  const float xyz[6] = {0, 0, 0, NAN, 1, 1};
  io::writeNpy((dir / "nan.npy").string(), io::DType::Float32, {2, 3}, xyz);
  struct Case {
    std::vector<std::string> args;
    std::string part;
  };
  const std::string out = (dir / "o.png").string();
  const std::vector<Case> cases = {
      {{"render", (dir / "missing.ply").string(), "-o", out}, "missing.ply: no such file"},
      {{"render", (dir / "nan.npy").string(), "-o", out}, "nan.npy: 1 of 2 points have NaN"},
      {{"render", "builtin:tabletop", "--color", "curvature", "-o", out},
       "has no field 'curvature'"},
      {{"render", "builtin:tabletop", "--color", "objectness", "-o", out},
       "needs a prediction bundle"},

      {{"render", "builtin:tabletop", "--colormap", "jet", "-o", out}, "unknown colormap 'jet'"},
      {{"render", "builtin:tabletop", "--range", "1:0", "-o", out}, "--range expects MIN:MAX"},
      {{"render", "builtin:tabletop", "--view", "sensor", "-o", out},
       "--view sensor needs an RGB-D frame"},
      {{"render", "builtin:tabletop", "--view", (dir / "nope.json").string(), "-o", out},
       "nope.json: no such file"},
  };
  for (const auto& c : cases) {
    const auto r = runCli(c.args);
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find(c.part), std::string::npos) << r.output;
  }
  EXPECT_FALSE(fs::exists(out));
  const auto dropped = runCli({"render", (dir / "nan.npy").string(), "--drop-nan", "-o", out});
  EXPECT_EQ(dropped.exitCode, 0) << dropped.output;
}

}  // namespace
}  // namespace graspscope
