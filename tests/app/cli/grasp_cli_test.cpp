// graspscope: tests/app/cli/grasp_cli_test.cpp — nms, collide and render --grasps end to end.
#include <gtest/gtest.h>

#include <optional>

#include "io/dataset/input.h"
#include "io/dataset/view_landscape.h"
#include "io/formats/atomic_file.h"
#include "io/formats/grasp_files.h"
#include "io/formats/npy.h"
#include "io/formats/npz.h"
#include "io/formats/png_io.h"
#include "tests/support/cli_runner.h"
#include "tests/support/image_compare.h"
#include "tests/support/scene_grasps.h"
#include "tests/support/test_paths.h"

namespace graspscope {
namespace {
namespace fs = std::filesystem;
using test::runCli;

TEST(GraspCli, NmsVerbReproducesTheReference) {
  GRASPSCOPE_REQUIRE_FIXTURES();
  const fs::path dir = test::freshOutputDir("cli_nms");
  const auto r = runCli({"nms", (test::fixturesDir() / "nms_input_2000.npy").string(), "-o",
                         (dir / "k.npy").string()});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("kept 1238 of 2000"), std::string::npos) << r.output;
  const io::NpyArray got = io::readNpy((dir / "k.npy").string());
  const io::NpyArray want = io::readNpy((test::fixturesDir() / "nms_output_2000.npy").string());
  EXPECT_EQ(got.dtype, io::DType::Float64);
  EXPECT_EQ(got.shape, want.shape);
  EXPECT_EQ(got.bytes, want.bytes);  // bit for bit
  // Looser thresholds keep fewer.
  const auto loose =
      runCli({"nms", (test::fixturesDir() / "nms_input_2000.npy").string(), "--translation", "0.1",
              "--rotation-deg", "90", "-o", (dir / "l.npy").string()});
  ASSERT_EQ(loose.exitCode, 0) << loose.output;
  EXPECT_LT(io::readGraspGroup((dir / "l.npy").string()).size(), 1238u);
  // Tied scores: grasp_nms's own output, rows and order (a stable sort would keep 1,529).
  const auto ties = runCli({"nms", (test::fixturesDir() / "nms_ties_input_4000.npy").string(), "-o",
                            (dir / "t.npy").string()});
  ASSERT_EQ(ties.exitCode, 0) << ties.output;
  const io::NpyArray gotTies = io::readNpy((dir / "t.npy").string());
  const io::NpyArray wantTies = io::readNpy((test::fixturesDir() / "nms_ties_output.npy").string());
  EXPECT_EQ(gotTies.shape, wantTies.shape);
  EXPECT_EQ(gotTies.bytes, wantTies.bytes);
}

TEST(GraspCli, CollideVerbReproducesGraspnetBaseline) {
  GRASPSCOPE_REQUIRE_REAL_FRAME();
  GRASPSCOPE_REQUIRE_FIXTURES();
  const fs::path dir = test::freshOutputDir("cli_collide");
  const auto r = runCli({"collide", test::realFrameDir().string(), "--grasps",
                         (test::fixturesDir() / "collision_grasps_1024.npy").string(), "-o",
                         (dir / "m.npy").string(), "--report", (dir / "r.json").string()});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("863 of 1024 grasps collide, 99 are empty"), std::string::npos)
      << r.output;
  const io::NpyArray mask = io::readNpy((dir / "m.npy").string());
  EXPECT_EQ(mask.dtype, io::DType::Bool);
  const io::NpzReader expected((test::fixturesDir() / "collision_expected_1024.npz").string());
  EXPECT_EQ(mask.toInt64(), expected.read("collision").toInt64());
  EXPECT_TRUE(fs::file_size(dir / "r.json") > 1000);
}

TEST(GraspCli, RenderDrawsTheTopGraspsAfterNmsAndCollision) {
  const fs::path dir = test::freshOutputDir("cli_render_grasps");
  io::writeGraspGroup((dir / "g.npy").string(), test::tableTopGrasps());
  const std::string g = (dir / "g.npy").string();
  const auto plain = runCli({"render", "builtin:tabletop", "--grasps", g, "--width", "320",
                             "--height", "240", "-o", (dir / "a.png").string()});
  ASSERT_EQ(plain.exitCode, 0) << plain.output;
  // NMS is on by default (the README's overlay); the log names only the steps that ran.
  EXPECT_NE(plain.output.find("grasps: 5 read, 5 after NMS, 5 drawn (top 50)"), std::string::npos)
      << plain.output;
  EXPECT_EQ(plain.output.find("collision"), std::string::npos) << plain.output;
  const auto raw = runCli({"render", "builtin:tabletop", "--grasps", g, "--no-nms", "--top", "0",
                           "--width", "320", "--height", "240", "-o", (dir / "c.png").string()});
  ASSERT_EQ(raw.exitCode, 0) << raw.output;
  EXPECT_NE(raw.output.find("grasps: 5 read, 5 drawn\n"), std::string::npos) << raw.output;
  test::expectUserError(runCli({"render", "builtin:tabletop", "--grasps", g, "--nms", "--no-nms",
                                "-o", (dir / "d.png").string()}),
                        "--nms and --no-nms contradict");
  const auto filtered =
      runCli({"render", "builtin:tabletop", "--grasps", g, "--nms", "--collision", "--top", "2",
              "--width", "320", "--height", "240", "-o", (dir / "b.png").string()});
  ASSERT_EQ(filtered.exitCode, 0) << filtered.output;
  EXPECT_NE(filtered.output.find("after the collision filter, 2 drawn (top 2)"), std::string::npos)
      << filtered.output;
  EXPECT_NE(io::readFileBytes((dir / "a.png").string()),
            io::readFileBytes((dir / "b.png").string()));
}

TEST(GraspCli, TheRealFrameGetsAFramedPictureOfTheCollisionFixturesVerdicts) {
  // The demo's real-frame grasp picture: the shared collision fixture's grasps on the real
  // Kinect frame, collided ones kept in the flagged colour, framed as report pictures are.
  GRASPSCOPE_REQUIRE_REAL_FRAME();
  GRASPSCOPE_REQUIRE_FIXTURES();
  const fs::path dir = test::freshOutputDir("cli_real_collision_picture");
  const std::string png = (dir / "real.png").string(), view = (dir / "v.json").string();
  const auto r =
      runCli({"render", test::realFrameDir().string(), "--view", "fit", "--grasps",
              (test::fixturesDir() / "collision_grasps_1024.npy").string(), "--show-collided",
              "--nms", "--top", "50", "--save-view", view, "-o", png});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("50 drawn"), std::string::npos) << r.output;
  const ImageRgba8 image = test::readPngRgba(png);
  EXPECT_EQ(image.width, 1280);
  std::size_t flagged = 0, legendSwatch = 0;
  int top = image.height, bottom = -1;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const Rgb8 c = image.rgb(x, y);
      if (!(c.r > 150 && c.g > 110 && c.b < 60 && c.r > c.g)) continue;  // "collides" yellow
      ++flagged;
      top = std::min(top, y);
      bottom = std::max(bottom, y);
      legendSwatch += x >= 980 && y < 90;  // in the legend column at the top right
    }
  EXPECT_GT(flagged, 2000u);     // thick enough to read at 1280x720
  EXPECT_GT(legendSwatch, 50u);  // the legend names the yellow: "collides"
  // Framed: the grippers span the picture's height (4 % margins), none cut at the edges.
  EXPECT_GT(bottom - top, 0.85 * image.height);
  EXPECT_GT(top, 0);
  EXPECT_LT(bottom, image.height - 1);
  const auto saved = io::readFileBytes(view);
  EXPECT_NE(std::string(saved.begin(), saved.end()).find("intrinsics"), std::string::npos);
}

TEST(GraspCli, BadGraspFilesAreRefusedClearly) {
  const fs::path dir = test::freshOutputDir("cli_bad_grasps");
  std::vector<double> r16(32, 0.0);
  io::writeNpy((dir / "n16.npy").string(), io::DType::Float64, {2, 16}, r16.data());
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"nms", (dir / "n16.npy").string(), "-o", (dir / "o.npy").string()},
           {"render", "builtin:tabletop", "--grasps", (dir / "n16.npy").string(), "-o",
            (dir / "o.png").string()},
           {"collide", "builtin:tabletop", "--grasps", (dir / "n16.npy").string(), "-o",
            (dir / "o.npy").string()}}) {
    const auto r = runCli(args);
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("n16.npy: grasp array is (2, 16) float64"), std::string::npos)
        << r.output;
  }
  EXPECT_FALSE(fs::exists(dir / "o.npy"));
  EXPECT_FALSE(fs::exists(dir / "o.png"));
  const auto missing = runCli({"nms", (dir / "nope.npy").string(), "-o", (dir / "o.npy").string()});
  EXPECT_NE(missing.output.find("nope.npy: no such file"), std::string::npos) << missing.output;
}

}  // namespace
}  // namespace graspscope

namespace graspscope {
namespace {

TEST(SynthCli, GeneratesADatasetThatRenderAndLabelsToGraspsRead) {
  const fs::path dir = test::freshOutputDir("cli_synth");
  const std::string root = (dir / "ds").string();
  const auto r = runCli({"synth", "--out", root, "--frames", "2", "--objects", "5:5", "--camera",
                         "kinect", "--models", "9", "--label-spacing", "0.03", "--seed", "3"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("2 frames written"), std::string::npos) << r.output;
  const auto again =
      runCli({"synth", "--out", root, "--frames", "2", "--objects", "5:5", "--camera", "kinect",
              "--models", "9", "--label-spacing", "0.03", "--seed", "3"});
  EXPECT_NE(again.output.find("0 frames written (2 already there)"), std::string::npos)
      << again.output;
  const auto gt = runCli(
      {"labels-to-grasps", root, "--scene", "0", "--frame", "1", "-o", (dir / "gt.npy").string()});
  ASSERT_EQ(gt.exitCode, 0) << gt.output;
  EXPECT_GT(io::readGraspGroup((dir / "gt.npy").string()).size(), 0u);
  const auto pic = runCli({"render", root, "--scene", "0", "--frame", "1", "--color", "label",
                           "--grasps", (dir / "gt.npy").string(), "--nms", "--width", "640",
                           "--height", "360", "-o", (dir / "f.png").string()});
  ASSERT_EQ(pic.exitCode, 0) << pic.output;
  EXPECT_EQ(io::readPng((dir / "f.png").string()).width, 640);
  const auto missing = runCli({"render", root, "--scene", "3", "-o", (dir / "x.png").string()});
  EXPECT_EQ(missing.exitCode, 1);
  EXPECT_NE(missing.output.find("scene_0003/kinect: no such scene/camera"), std::string::npos)
      << missing.output;
  const auto bad = runCli({"synth", "--out", (dir / "bad").string(), "--objects", "9:2"});
  EXPECT_EQ(bad.exitCode, 1);
  EXPECT_NE(bad.output.find("--objects MIN:MAX"), std::string::npos) << bad.output;
}

}  // namespace
}  // namespace graspscope

namespace graspscope {
namespace {

TEST(GraspnessCli, WritesFilesAndRendersGraspnessAndALandscape) {
  const fs::path dir = test::freshOutputDir("cli_graspness");
  const std::string root = (dir / "ds").string();
  ASSERT_EQ(runCli({"synth", "--out", root, "--frames", "2", "--objects", "5:5", "--camera",
                    "kinect", "--models", "9", "--label-spacing", "0.02", "--seed", "5"})
                .exitCode,
            0);
  const auto g = runCli({"graspness", root, "--camera", "kinect", "--frames", "0:2"});
  ASSERT_EQ(g.exitCode, 0) << g.output;
  EXPECT_NE(g.output.find("wrote 2 graspness files"), std::string::npos) << g.output;
  const io::NpyArray a = io::readNpy(root + "/graspness/scene_0000/kinect/0001.npy");
  EXPECT_EQ(a.dtype, io::DType::Float64);
  EXPECT_EQ(a.shape.size(), 2u);
  const auto resumed = runCli({"graspness", root, "--resume"});
  EXPECT_NE(resumed.output.find("wrote 0 graspness files"), std::string::npos) << resumed.output;
  // The landscape of an object point with a label point within reach; a table point has none.
  io::InputOptions frame1;
  frame1.frame = 1;
  frame1.groundTruthGraspness = true;  // the cloud --color graspness draws, which INDEX counts
  const PointCloud cloud = io::loadInput(root, frame1).cloud;
  const ScalarField* label = cloud.field("label");
  ASSERT_NE(label, nullptr);
  const io::GraspNetLayout layout(root);
  std::optional<std::size_t> objectPoint;
  for (std::size_t i = 0; i < cloud.size() && !objectPoint; i += 997)
    if (label->values[i] > 0 &&
        io::computeViewLandscape(layout, 0, "kinect", 1, cloud.positions[i]).hasGroundTruth())
      objectPoint = i;
  ASSERT_TRUE(objectPoint.has_value());
  std::size_t tablePoint = 0;
  while (label->values[tablePoint] != 0)
    ++tablePoint;
  const auto pic =
      runCli({"render", root, "--frame", "1", "--color", "graspness", "--landscape",
              std::to_string(*objectPoint), "--width", "640", "--height", "360", "--landscape-json",
              (dir / "l.json").string(), "-o", (dir / "g.png").string()});
  ASSERT_EQ(pic.exitCode, 0) << pic.output;
  const auto table = runCli({"render", root, "--frame", "1", "--color", "graspness", "--landscape",
                             std::to_string(tablePoint), "-o", (dir / "t.png").string()});
  EXPECT_EQ(table.exitCode, 1) << table.output;
  EXPECT_NE(table.output.find("no ground truth within"), std::string::npos) << table.output;
  EXPECT_FALSE(fs::exists(dir / "t.png"));
  EXPECT_NE(pic.output.find("read from"), std::string::npos) << pic.output;
  EXPECT_TRUE(fs::exists(dir / "g_closeup.png"));
  EXPECT_GT(fs::file_size(dir / "l.json"), 10000u);
  const auto noDataset = runCli(
      {"render", "builtin:tabletop", "--color", "graspness", "-o", (dir / "x.png").string()});
  EXPECT_EQ(noDataset.exitCode, 1);
  EXPECT_NE(noDataset.output.find("--color graspness needs a dataset root"), std::string::npos)
      << noDataset.output;
  const auto badFrames = runCli({"graspness", root, "--frames", "7:9"});
  EXPECT_EQ(badFrames.exitCode, 1);
  EXPECT_NE(badFrames.output.find("--frames 7:9 selects nothing"), std::string::npos)
      << badFrames.output;
}

}  // namespace
}  // namespace graspscope
