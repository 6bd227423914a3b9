// graspscope: tests/app/cli/report_cli_test.cpp — verdicts on pictures: `render --verdicts` colours
// grippers by the verdict palette, and `graspscope report` writes pictures, index.html and
// results.json.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>

#include "engine/color/colormap.h"
#include "engine/eval/verdict_category.h"
#include "engine/grasp/gripper.h"
#include "engine/scene/point_style.h"
#include "io/dataset/eval_dataset.h"
#include "io/dataset/eval_results.h"
#include "io/dataset/eval_run.h"
#include "io/dataset/report_page.h"
#include "io/formats/atomic_file.h"
#include "io/formats/grasp_files.h"
#include "io/formats/view_spec_json.h"
#include "tests/io/dataset/eval_test_dataset.h"
#include "tests/support/cli_runner.h"
#include "tests/support/image_compare.h"
#include "tests/support/test_paths.h"

namespace graspscope {
namespace {
namespace fs = std::filesystem;
using test::runCli;

using test::says;

// Pixels whose colour is exactly a verdict palette entry, by category.
std::set<int> paletteColoursIn(const ImageRgba8& image) {
  std::set<int> found;
  const Colormap& palette = colormap(ColormapId::Verdict);
  for (int c = 0; c < kVerdictCategoryCount; ++c) {
    const Rgb8 want = toRgb8(palette.category(c));
    for (std::size_t i = 0; i + 3 < image.pixels.size(); i += 4)
      if (image.pixels[i] == want.r && image.pixels[i + 1] == want.g &&
          image.pixels[i + 2] == want.b) {
        found.insert(c);
        break;
      }
  }
  return found;
}

struct Evaluated {
  std::string dump, verdicts;
};

// Each test evaluates into its own folder: ctest runs tests in parallel processes, and a shared
// folder was emptied by one while the other read its verdicts.
Evaluated evaluateRandom(const std::string& name) {
  const auto& d = test::evalTestDataset();
  const fs::path dir = test::freshOutputDir("report_eval_random_" + name);
  const auto r =
      runCli({"eval", d.root, "--dump", d.randomDump, "-o", (dir / "results.json").string()});
  EXPECT_EQ(r.exitCode, 0) << r.output;
  return {io::dumpPath(d.randomDump, 0, "kinect", 0),
          io::verdictPath((dir / "results_verdicts").string(), 0, "kinect", 0)};
}

TEST(RenderVerdicts, GrippersTakeTheColoursOfTheirVerdicts) {
  const auto& d = test::evalTestDataset();
  const Evaluated e =
      evaluateRandom(::testing::UnitTest::GetInstance()->current_test_info()->name());
  const std::vector<GraspEvalVerdict> verdicts = io::readVerdicts(e.verdicts);
  std::set<int> expected;
  for (const auto& v : verdicts)
    if (v.stage == EvalStage::Evaluated) expected.insert(static_cast<int>(verdictCategory(v)));
  ASSERT_FALSE(expected.empty());
  const fs::path out = test::freshOutputDir("render_verdicts") / "v.png";
  const auto r =
      runCli({"render", d.root, "--scene", "0", "--frame", "0", "--color", "depth", "--colormap",
              "gray", "--grasps", e.dump, "--verdicts", e.verdicts, "-o", out.string()});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  // Flat-shaded grippers show their palette colour somewhere (the headlight keeps faces facing
  // the camera at full colour); grey points cannot produce these saturated colours.
  const std::set<int> found = paletteColoursIn(test::readPngRgba(out.string()));
  for (int c : expected)
    if (c != static_cast<int>(VerdictCategory::RemovedByTopK)) EXPECT_TRUE(found.count(c)) << c;

  // "failed because collision" draws only the collided ones.
  const auto only = runCli({"render", d.root, "--grasps", e.dump, "--verdicts", e.verdicts,
                            "--verdict-filter", "collision", "-o", out.string()});
  ASSERT_EQ(only.exitCode, 0) << only.output;
  std::size_t collided = 0;
  for (const auto& v : verdicts)
    collided += v.stage == EvalStage::Evaluated && v.outcome == EvalOutcome::Collision;
  EXPECT_TRUE(says(only, std::to_string(collided) + " drawn")) << only.output;
}

TEST(RenderVerdicts, RefusesVerdictsOfOtherGraspsAndUnknownFilters) {
  const auto& d = test::evalTestDataset();
  const Evaluated e =
      evaluateRandom(::testing::UnitTest::GetInstance()->current_test_info()->name());
  const fs::path out = test::freshOutputDir("render_verdicts_bad") / "v.png";
  const std::string gt = io::dumpPath(d.gtDump, 0, "kinect", 0);  // another row count
  auto r = runCli({"render", d.root, "--grasps", gt, "--verdicts", e.verdicts, "-o", out.string()});
  EXPECT_NE(r.exitCode, 0);
  EXPECT_TRUE(says(r, e.verdicts)) << r.output;
  EXPECT_TRUE(says(r, "verdicts of another frame or dump")) << r.output;
  r = runCli({"render", d.root, "--grasps", e.dump, "--verdicts", e.verdicts, "--verdict-filter",
              "bogus", "-o", out.string()});
  EXPECT_NE(r.exitCode, 0);
  EXPECT_TRUE(says(r, "unknown verdict filter")) << r.output;
  r = runCli(
      {"render", d.root, "--grasps", e.dump, "--grasp-color", "verdict", "-o", out.string()});
  EXPECT_NE(r.exitCode, 0);
  EXPECT_TRUE(says(r, "--verdicts")) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(Report, WritesPicturesPageAndResults) {
  const auto& d = test::evalTestDataset();
  const fs::path dir = test::freshOutputDir("report_random") / "report";
  const auto r =
      runCli({"report", d.root, "--dump", d.randomDump, "--width", "320", "-o", dir.string()});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  for (int f = 0; f < 2; ++f) {
    const std::string png =
        (dir / ("frames/scene_0000_kinect_000" + std::to_string(f) + ".png")).string();
    ASSERT_TRUE(fs::exists(png)) << png;
    EXPECT_EQ(test::readPngRgba(png).width, 320);
  }
  const auto html = io::readFileBytes((dir / "index.html").string());
  const std::string page(html.begin(), html.end());
  EXPECT_NE(page.find("frames/scene_0000_kinect_0001.png"), std::string::npos);
  EXPECT_NE(page.find("AP0.8"), std::string::npos);
  const io::EvalRun run = io::readEvalResults((dir / "results.json").string());
  ASSERT_EQ(run.scenes.size(), 1u);
  EXPECT_EQ(run.scenes[0].frames.size(), 2u);
  EXPECT_TRUE(fs::exists(io::verdictPath((dir / "verdicts").string(), 0, "kinect", 1)));
  // Where the AP went: the section, a bar per scene and object, both plots; the results read
  // back with the decomposition that adds up to each frame's AP.
  EXPECT_NE(page.find("<h2>Where the AP went</h2>"), std::string::npos);
  EXPECT_NE(page.find("precision@k (%)"), std::string::npos);
  EXPECT_NE(page.find("where its AP went"), std::string::npos);
  EXPECT_NE(page.find("<th class=l>lost to</th>"), std::string::npos);  // random grasps lose
  ASSERT_TRUE(run.decomposed);
  EXPECT_FALSE(run.objectShares.empty());
  for (const io::FrameScore& f : run.scenes[0].frames)
    for (std::size_t j = 0; j < 6; ++j)
      EXPECT_NEAR(f.shares.total(j), 1.0, 1e-12);
}

TEST(Report, CaptionsSayWhatThePicturesShowAndHowContactsWereFound) {
  const auto& d = test::evalTestDataset();
  fs::path dir;
  const auto page = [&](const std::string& name, std::vector<std::string> extra) {
    dir = test::freshOutputDir("report_caption_" + name) / "report";
    std::vector<std::string> args = {"report",  d.root, "--dump", d.randomDump,
                                     "--width", "160",  "-o",     dir.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = runCli(args);
    EXPECT_EQ(r.exitCode, 0) << r.output;
    const auto bytes = io::readFileBytes((dir / "index.html").string());
    return std::string(bytes.begin(), bytes.end());
  };
  const std::string plain = page("default", {});
  const std::string height = page("height", {"--color", "height", "--show", "failed"});
  EXPECT_NE(plain, height);
  EXPECT_NE(plain.find("ground-truth graspness (viridis, 0 to 1)"), std::string::npos) << plain;
  EXPECT_NE(plain.find("<code>evaluated</code>"), std::string::npos);
  EXPECT_NE(height.find("height above the table (viridis, m)"), std::string::npos) << height;
  EXPECT_NE(height.find("<code>failed</code>"), std::string::npos);
  EXPECT_EQ(height.find("graspness (viridis"), std::string::npos);
  // The contact model named is the one results.json records, not a fixed phrase.
  const io::EvalRun run = io::readEvalResults((dir / "results.json").string());
  ASSERT_FALSE(run.scenes.empty());
  ASSERT_FALSE(run.scenes[0].contactModels.empty());
  EXPECT_NE(height.find("contacts: " + run.scenes[0].contactModels.begin()->second),
            std::string::npos)
      << height;
  EXPECT_EQ(height.find("contacts on the meshes"), std::string::npos);
}

PixelRect rectFrom(const nlohmann::json& a) {
  return {a[0].get<float>(), a[1].get<float>(), a[2].get<float>(), a[3].get<float>()};
}

TEST(Report, FramesEveryEvaluatedGripperWholeWithTheLegendsBesideThem) {
  const auto& d = test::evalTestDataset();
  const fs::path dir = test::freshOutputDir("report_framing") / "report";
  const auto r = runCli({"report", d.root, "--dump", d.randomDump, "-o", dir.string()});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  for (int f = 0; f < d.frames; ++f) {
    const std::string stem = (dir / ("frames/scene_0000_kinect_000" + std::to_string(f))).string();
    const auto bytes = io::readFileBytes(stem + ".json");
    const nlohmann::json layout = nlohmann::json::parse(bytes.begin(), bytes.end());
    const ViewSpec view = io::viewSpecFromJson(layout["view"].dump(), stem + ".json");
    EXPECT_EQ(view.width, 640);
    const PixelRect area = rectFrom(layout["scene_area"]);
    std::vector<PixelRect> legends;
    for (const auto& l : layout["legends"])
      legends.push_back(rectFrom(l));
    ASSERT_EQ(legends.size(), 2u);  // graspness and the verdicts

    // Every evaluated grasp's gripper projects inside the picture, left of the legends.
    const GraspGroup grasps = io::readGraspGroup(io::dumpPath(d.randomDump, 0, "kinect", f));
    const auto verdicts =
        io::readVerdicts(io::verdictPath((dir / "verdicts").string(), 0, "kinect", f));
    ASSERT_EQ(verdicts.size(), grasps.size());
    PixelRect box{1e9f, 1e9f, -1e9f, -1e9f};
    std::size_t evaluated = 0;
    for (std::size_t i = 0; i < grasps.size(); ++i) {
      if (verdicts[i].stage != EvalStage::Evaluated) continue;
      ++evaluated;
      for (const auto& v : gripperMesh(grasps[i], io::defaultGripperSpec().drawing).vertices) {
        const auto px = projectToPixel(view, v);
        ASSERT_TRUE(px);
        box = {std::min(box.x0, float(px->x())), std::min(box.y0, float(px->y())),
               std::max(box.x1, float(px->x())), std::max(box.y1, float(px->y()))};
      }
    }
    ASSERT_GT(evaluated, 10u);
    EXPECT_GE(box.x0, area.x0);
    EXPECT_GE(box.y0, area.y0);
    EXPECT_LE(box.x1, area.x1);
    EXPECT_LE(box.y1, area.y1);
    EXPECT_GE(box.y0, 0.f);
    EXPECT_LE(box.y1, 360.f);
    for (const PixelRect& l : legends) {
      EXPECT_FALSE(l.overlaps(box)) << "legend over the grippers in frame " << f;
      EXPECT_LE(l.x1, 640.f);
      EXPECT_GE(l.y0, 0.f);
      EXPECT_LE(l.y1, 360.f);
    }
    // Framed, not a thumbnail: the grippers span most of the scene area on one axis.
    EXPECT_TRUE(box.x1 - box.x0 > 0.6f * (area.x1 - area.x0) ||
                box.y1 - box.y0 > 0.6f * (area.y1 - area.y0));

    // The points under the verdict colours are muted: no viridis-purple table is left.
    const ImageRgba8 image = test::readPngRgba(stem + ".png");
    const Rgb8 purple = toRgb8(colormap(ColormapId::Viridis).sample(0.f));
    std::size_t purpleLike = 0;
    for (std::size_t i = 0; i + 3 < image.pixels.size(); i += 4)
      purpleLike += std::abs(image.pixels[i] - purple.r) < 16 &&
                    std::abs(image.pixels[i + 1] - purple.g) < 16 &&
                    std::abs(image.pixels[i + 2] - purple.b) < 16;
    EXPECT_LT(purpleLike, image.pixels.size() / 4 / 1000) << "frame " << f;
  }
}

// Each frame's five worst lost positions come with explain's close-up: one picture per listed
// row, named by its dump row, linked from the page; --closeups 2 draws two of the five and
// --closeups 0 none.
TEST(Report, DrawsACloseUpOfEachWorstLostPosition) {
  const auto& d = test::evalTestDataset();
  const fs::path root = test::freshOutputDir("report_closeups");
  for (const std::string n : {"5", "2", "0"}) {
    const fs::path dir = root / ("closeups_" + n);
    const auto r = runCli({"report", d.root, "--dump", d.randomDump, "--width", "320", "--closeups",
                           n, "-o", dir.string()});
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const auto html = io::readFileBytes((dir / "index.html").string());
    const std::string page(html.begin(), html.end());
    std::vector<io::ReportFrame> frames;
    const io::EvalRun run = io::readEvalResults((dir / "results.json").string());
    for (const auto& f : run.scenes[0].frames)
      frames.push_back({0, f, "", {}, {}});
    io::attachWorstLostPositions(frames, (dir / "verdicts").string(), "kinect", 50);
    std::size_t drawn = 0;
    for (const io::ReportFrame& f : frames) {
      ASSERT_EQ(f.worst.size(), 5u);  // random grasps: more than five lose AP
      for (std::size_t k = 0; k < f.worst.size(); ++k) {
        const std::string name = io::reportCloseupName(0, "kinect", f.score.frame, f.worst[k].row);
        const bool want = k < static_cast<std::size_t>(std::stoi(n));
        EXPECT_EQ(fs::exists(dir / name), want) << name;
        EXPECT_EQ(page.find("src=\"" + name + "\"") != std::string::npos, want) << name;
        if (want) {
          EXPECT_EQ(test::readPngRgba((dir / name).string()).width, 360);
          ++drawn;
        }
      }
    }
    EXPECT_EQ(drawn, 2 * static_cast<std::size_t>(std::stoi(n)));
    // Each frame and each worst row link into the served viewer (graspscope serve).
    EXPECT_NE(page.find("href=\"http://localhost:8765/#scene=0&amp;frame=1&amp;camera=kinect\""),
              std::string::npos);
    EXPECT_NE(page.find("#scene=0&amp;frame=0&amp;camera=kinect&amp;grasp=" +
                        std::to_string(frames[0].worst[0].row) + "\""),
              std::string::npos);
    EXPECT_NE(page.find("graspscope serve " + d.root), std::string::npos);
  }
  const fs::path bare = root / "no_links";
  ASSERT_EQ(runCli({"report", d.root, "--dump", d.randomDump, "--width", "320", "--closeups", "0",
                    "--viewer", "none", "-o", bare.string()})
                .exitCode,
            0);
  const auto html = io::readFileBytes((bare / "index.html").string());
  EXPECT_EQ(std::string(html.begin(), html.end()).find("8765"), std::string::npos);
  expectUserError(runCli({"report", d.root, "--dump", d.randomDump, "--closeups", "6", "-o",
                          (root / "six").string()}),
                  "--closeups must be between 0 and 5");
}

TEST(Report, RefusesABadWidthBeforeWriting) {
  const auto& d = test::evalTestDataset();
  const fs::path dir = test::freshOutputDir("report_bad") / "report";
  const auto r =
      runCli({"report", d.root, "--dump", d.randomDump, "--width", "10", "-o", dir.string()});
  EXPECT_NE(r.exitCode, 0);
  EXPECT_TRUE(says(r, "--width")) << r.output;
  EXPECT_FALSE(fs::exists(dir / "index.html"));
}

}  // namespace
}  // namespace graspscope
