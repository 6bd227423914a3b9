// graspscope: tests/app/cli/trust_test.cpp — nothing silently wrong (issue "Nothing silently
// wrong"): usage errors exit 1 and name the option, every bad value is refused before a byte is
// written, no input is ever touched, and logs name only what happened.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "engine/annotation/annotations.h"
#include "engine/grasp/grasp.h"
#include "io/annotation/annotation_sidecar.h"
#include "io/formats/atomic_file.h"
#include "io/formats/grasp_files.h"
#include "tests/support/cli_runner.h"
#include "tests/support/frame_fixtures.h"
#include "tests/support/image_compare.h"
#include "tests/support/scene_grasps.h"
#include "tests/support/shared_dataset.h"
#include "tests/support/test_paths.h"

namespace graspscope {
namespace {
namespace fs = std::filesystem;
using test::expectUserError;
using test::runCli;
using test::says;

std::string bytesOf(const fs::path& p) {
  const auto b = io::readFileBytes(p.string());
  return std::string(b.begin(), b.end());
}

TEST(Trust, UsageErrorsExitOneAndAMisspelledVerbGetsASuggestion) {
  auto r = runCli({"rendr", "builtin:tabletop"});
  expectUserError(r, "unknown verb 'rendr'; did you mean 'render'?");
  r = runCli({"evl"});
  expectUserError(r, "did you mean 'eval'?");
  expectUserError(runCli({"render", "builtin:tabletop", "-o"}), "-o");  // a missing value
  expectUserError(runCli({"render", "builtin:tabletop", "--no-such-flag", "-o", "x.png"}),
                  "--no-such-flag");
  expectUserError(runCli({}), "no verb given");
  expectUserError(runCli({"-q"}), "no verb given");
  r = runCli({"--version"});
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(says(r, "graspscope 0.1.0 (")) << r.output;
  EXPECT_EQ(runCli({"render", "--help"}).exitCode, 0);
}

TEST(Trust, BadOptionValuesAreRefusedNamingTheOptionBeforeAnyWork) {
  const fs::path dir = test::freshOutputDir("trust_options");
  const std::string out = (dir / "o.png").string(), npy = (dir / "o.npy").string();
  const std::string ds = test::sharedSyntheticDataset();
  io::writeGraspGroup((dir / "g.npy").string(), test::tableTopGrasps());
  const std::string g = (dir / "g.npy").string();
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"render", "builtin:tabletop", "--grasps", g, "--top", "-1", "-o", out},
       "--top must be a whole number >= 0"},
      {{"render", "builtin:tabletop", "--grasps", g, "--min-score", "nan", "-o", out},
       "--min-score must be a finite number"},
      {{"render", "builtin:tabletop", "--grasps", g, "--threshold", "-1", "-o", out},
       "--threshold: must be a number >= 0"},
      {{"collide", "builtin:tabletop", "--grasps", g, "--threshold", "-1", "-o", npy},
       "--threshold: must be a number >= 0"},
      {{"collide", "builtin:tabletop", "--grasps", g, "--voxel", "0", "-o", npy},
       "--voxel: must be a number > 0"},
      {{"nms", g, "-o", npy, "--rotation-deg", "400"}, "--rotation-deg must be an angle in"},
      {{"graspness", ds, "--frames", "-3:2"}, "no negative ids"},
      {{"graspness", ds, "--frames", "5:2"}, "B must be greater than A"},
      {{"eval", ds, "--dump", ds, "--scenes", "3:1", "-o", (dir / "r.json").string()},
       "B must be greater than A"},
      {{"synth", "--out", (dir / "s").string(), "--models", "0"}, "--models: must be"},
      {{"synth", "--out", (dir / "s").string(), "--seed", "-1"}, "--seed: must be an integer"},
      {{"synth", "--out", (dir / "s").string(), "--frames", "300"}, "--frames: must be"},
      {{"labels-to-grasps", ds, "--camera", "azure", "-o", npy},
       "--camera must be kinect or realsense"},
      {{"render", ds, "--camera", "azure", "-o", out}, "--camera: must be kinect or realsense"},
      {{"eval", ds, "--dump", ds, "--camera", "azure", "-o", (dir / "r.json").string()},
       "--camera must be kinect or realsense"},
      {{"render", ds, "--scene", "-1", "-o", out}, "--scene: must be an integer >= 0"},
      {{"labels-to-grasps", ds, "--frame", "-2", "-o", npy}, "--frame must be an id >= 0"},
      {{"train", ds, "--out", (dir / "m").string(), "--lr", "-1"}, "--lr: must be a number > 0"},
      {{"train", ds, "--out", (dir / "m").string(), "--epochs", "0"}, "--epochs: must be"},
      {{"detect", "builtin:tabletop", "--points", "0", "-o", (dir / "b.npz").string()},
       "--points: must be"},
  };
  for (const auto& [args, message] : cases) {
    std::string line;
    for (const auto& a : args)
      line += a + " ";
    SCOPED_TRACE(line);
    expectUserError(runCli(args), message);
  }
  for (const char* written : {"o.png", "o.npy", "s", "m", "r.json", "b.npz"})
    EXPECT_FALSE(fs::exists(dir / written)) << written;
}

TEST(Trust, SynthAndTrainRefuseWhatCannotWorkBeforeCreatingTheirFolders) {
  const fs::path dir = test::freshOutputDir("trust_no_folders");
  // 50 to 60 objects cannot be laid out on one table: refused before the folder exists.
  expectUserError(runCli({"synth", "--out", (dir / "crowded").string(), "--objects", "50:60",
                          "--scenes", "1", "--frames", "1", "--no-labels"}),
                  "could place only");
  EXPECT_FALSE(fs::exists(dir / "crowded"));
  // A dataset whose train split is empty is refused unless --scenes says what to train on (the
  // shared dataset's splits.json puts its only scene in "test").
  const std::string ds = test::sharedSyntheticDataset();
  expectUserError(runCli({"train", ds, "--out", (dir / "model").string(), "--epochs", "1"}),
                  "has no scene in its train split");
  EXPECT_FALSE(fs::exists(dir / "model"));
}

TEST(Trust, ASidecarPathThatIsAnInputIsRefusedAndTheInputKeepsItsBytes) {
  const fs::path dir = test::freshOutputDir("trust_sidecar_input");
  test::writeSyntheticFrame(dir / "frame");
  const fs::path g = dir / "g.npy";
  GraspGroup grasps(3);
  for (std::size_t i = 0; i < grasps.size(); ++i)
    grasps[i].translation = Eigen::Vector3d(-0.2 + 0.01 * double(i), -0.15, 0.5);  // on the plane
  io::writeGraspGroup(g.string(), grasps);
  const std::string before = bytesOf(g);
  const auto r = runCli({"render", (dir / "frame").string(), "--grasps", g.string(),
                         "--annotations", g.string(), "-o", (dir / "o.png").string()});
  expectUserError(r, "a sidecar path must end in .json");
  // A .json that is an input (here the view file) is refused too.
  ASSERT_EQ(runCli({"render", (dir / "frame").string(), "--save-view", (dir / "v.json").string(),
                    "-o", (dir / "a.png").string()})
                .exitCode,
            0);
  const std::string view = bytesOf(dir / "v.json");
  expectUserError(
      runCli({"render", (dir / "frame").string(), "--view", (dir / "v.json").string(),
              "--annotations", (dir / "v.json").string(), "-o", (dir / "o.png").string()}),
      "is also an input");
  EXPECT_EQ(bytesOf(g), before);
  EXPECT_EQ(bytesOf(dir / "v.json"), view);
  EXPECT_FALSE(fs::exists(dir / "o.png"));
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".corrupt-"), std::string::npos) << e.path();
}

TEST(Trust, GraspsOfAnotherFrameAreRefusedUnlessAskedForAndThenWarned) {
  const std::string ds = test::sharedSyntheticDataset();
  const fs::path dir = test::freshOutputDir("trust_far_grasps");
  const std::string g0 = (dir / "frame0.npy").string();
  ASSERT_EQ(runCli({"labels-to-grasps", ds, "--frame", "0", "-o", g0}).exitCode, 0);
  // The same grasps, half a metre to the side: what another scene's file looks like.
  GraspGroup moved = io::readGraspGroup(g0);
  ASSERT_FALSE(moved.empty());
  for (Grasp& x : moved)
    x.translation.x() += 0.5;
  io::writeGraspGroup((dir / "moved.npy").string(), moved);
  auto r = runCli({"render", ds, "--grasps", g0, "-o", (dir / "ok.png").string()});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_FALSE(says(r, "grasp centres")) << r.output;
  const std::string png = (dir / "far.png").string();
  r = runCli({"render", ds, "--grasps", (dir / "moved.npy").string(), "-o", png});
  expectUserError(r, "its grasps do not sit on");
  EXPECT_TRUE(says(r, "median distance")) << r.output;
  EXPECT_FALSE(fs::exists(png));
  r = runCli(
      {"render", ds, "--grasps", (dir / "moved.npy").string(), "--allow-far-grasps", "-o", png});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(says(r, "WARNING: " + (dir / "moved.npy").string() + " does not sit on")) << r.output;
}

TEST(Trust, ImpossibleWidthsAndScoresAreReported) {
  const fs::path dir = test::freshOutputDir("trust_widths");
  GraspGroup grasps = test::tableTopGrasps();
  grasps[0].width = 5.0;
  grasps[1].width = -0.01;
  io::writeGraspGroup((dir / "g.npy").string(), grasps);
  const auto r = runCli({"render", "builtin:tabletop", "--grasps", (dir / "g.npy").string(),
                         "--allow-far-grasps", "-o", (dir / "o.png").string()});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(
      says(r, "2 of " + std::to_string(grasps.size()) + " grasps have a width outside (0, 0.2] m"))
      << r.output;
  // A fixed legend range that leaves scores out says so.
  const auto ranged =
      runCli({"render", "builtin:tabletop", "--grasps", (dir / "g.npy").string(),
              "--allow-far-grasps", "--grasp-range", "0:0.5", "-o", (dir / "p.png").string()});
  ASSERT_EQ(ranged.exitCode, 0) << ranged.output;
  EXPECT_TRUE(says(ranged, "score outside --grasp-range 0:0.5")) << ranged.output;
}

TEST(Trust, GroundTruthGraspnessComputedOnTheFlySaysItWasNotSaved) {
  const std::string ds = test::sharedSyntheticDatasetCopy("trust_graspness_log");
  const fs::path dir = test::freshOutputDir("trust_graspness_log_out");
  const auto r = runCli({"render", ds, "--color", "graspness", "-o", (dir / "g.png").string()});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(says(r, "ground-truth graspness computed (not saved")) << r.output;
  EXPECT_FALSE(fs::exists(fs::path(ds) / "graspness"));
}

TEST(Trust, PaintedLabelsAreNamedAndTheSceneStaysVisibleAroundThem) {
  const std::string ds = test::sharedSyntheticDatasetCopy("trust_painted");
  const fs::path dir = test::freshOutputDir("trust_painted_out");
  AnnotationDocument d;
  d.pointSpace = AnnotationPointSpace::FramePixels;
  d.pointCount = 1280u * 720u;
  d.pointLabels.assign(d.pointCount, PointLabel::Unlabelled);
  for (std::size_t y = 300; y < 400; ++y)
    for (std::size_t x = 500; x < 700; ++x)
      d.pointLabels[y * 1280 + x] = y < 350 ? PointLabel::Graspable : PointLabel::NotGraspable;
  const std::string sidecar = io::datasetSidecarPath(ds, 0, "kinect", 0);
  fs::create_directories(fs::path(sidecar).parent_path());
  io::saveAnnotations(sidecar, d);
  const std::string png = (dir / "a.png").string();
  const auto r = runCli({"render", ds, "--color", "annotation", "-o", png});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const ImageRgba8 image = test::readPngRgba(png);
  // Unlabelled points show the scene's RGB in grey: many shades, not the palette's one grey.
  std::set<int> greys;
  for (std::size_t k = 0; k + 3 < image.pixels.size(); k += 4)
    if (image.pixels[k] == image.pixels[k + 1] && image.pixels[k + 1] == image.pixels[k + 2])
      greys.insert(image.pixels[k]);
  EXPECT_GT(greys.size(), 30u);
}

TEST(Trust, TheDrawnTopKCanBeCappedPerObjectAndColouredByFriction) {
  const std::string ds = test::sharedSyntheticDataset();
  const fs::path dir = test::freshOutputDir("trust_per_object");
  const std::string g = (dir / "gt.npy").string();
  ASSERT_EQ(runCli({"labels-to-grasps", ds, "-o", g}).exitCode, 0);
  const std::string view = (dir / "v.json").string();
  auto r = runCli({"render", ds, "--grasps", g, "--per-object", "2", "--grasp-color", "friction",
                   "--save-view", view, "-o", (dir / "a.png").string()});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(says(r, "with at most 2 per object")) << r.output;
  // At most 2 of each object id are drawn: the log's count after the cap is <= 2 x objects.
  std::set<double> ids;
  for (const Grasp& x : io::readGraspGroup(g))
    ids.insert(x.objectId);
  const auto at = r.output.find(" with at most 2 per object");
  const auto start = r.output.rfind(", ", at) + 2;
  EXPECT_LE(std::stoul(r.output.substr(start, at - start)), 2 * ids.size()) << r.output;
  // The saved view keeps both, so render --view draws the same picture.
  const std::string text = bytesOf(view);
  EXPECT_NE(text.find("\"per_object\": 2"), std::string::npos) << text;
  EXPECT_NE(text.find("\"grasp_color\": \"friction\""), std::string::npos) << text;
  r = runCli({"render", ds, "--grasps", g, "--view", view, "-o", (dir / "b.png").string()});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(bytesOf(dir / "a.png"), bytesOf(dir / "b.png"));
  expectUserError(
      runCli({"render", ds, "--grasps", g, "--grasp-color", "mu", "-o", (dir / "c.png").string()}),
      "--grasp-color must be score, friction, verdict or transition");
}

TEST(Trust, EveryBenchProgramAnswersHelpAndABadPathWithItsUsage) {
  const fs::path bin = test::cliBinary().parent_path();
  std::size_t found = 0;
  for (const char* name :
       {"bench_viewer_frames", "bench_render_stages", "bench_grasps", "bench_graspness",
        "bench_eval", "bench_synth", "bench_sdf", "bench_picking", "bench_gsnet"}) {
    const fs::path program = bin / name;
    if (!fs::exists(program)) continue;  // GRASPSCOPE_BUILD_BENCH=OFF, or no LibTorch
    ++found;
    SCOPED_TRACE(name);
    const test::CliResult help = test::runProgram(program.string(), {"--help"});
    EXPECT_EQ(help.exitCode, 0) << help.output;
    EXPECT_TRUE(says(help, "usage: ")) << help.output;
    if (std::string(name) != "bench_picking") {  // the one without arguments
      const test::CliResult bad = test::runProgram(program.string(), {"/no/such/path"});
      EXPECT_EQ(bad.exitCode, 1) << bad.output;
      EXPECT_TRUE(says(bad, "usage: ")) << bad.output;
    }
  }
  EXPECT_GE(found, 1u) << "no bench program beside " << test::cliBinary();
}

}  // namespace
}  // namespace graspscope
