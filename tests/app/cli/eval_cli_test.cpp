// graspscope: tests/app/cli/eval_cli_test.cpp — `graspscope eval` end to end: results.json, the
// accuracy array and verdict files, and what it says about dumps it cannot score.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>

#include "io/dataset/eval_results.h"
#include "io/dataset/eval_run.h"
#include "io/formats/atomic_file.h"
#include "io/formats/png_io.h"
#include "tests/io/dataset/eval_test_dataset.h"
#include "tests/support/cli_runner.h"
#include "tests/support/test_paths.h"

namespace graspscope {
namespace {
namespace fs = std::filesystem;
using test::runCli;

test::CliResult eval(const std::string& dump, const fs::path& out,
                     std::vector<std::string> extra = {}) {
  std::vector<std::string> args = {
      "eval", test::evalTestDataset().root,   "--dump", dump, "--camera", "kinect",
      "-o",   (out / "results.json").string()};
  args.insert(args.end(), extra.begin(), extra.end());
  return runCli(args);
}

using test::says;

// A copy of the ground-truth dump to break.
fs::path copyOfGtDump(const fs::path& dir) {
  const fs::path dump = dir / "dump";
  fs::copy(test::evalTestDataset().gtDump, dump, fs::copy_options::recursive);
  return dump;
}

TEST(EvalCli, WritesResultsAccuracyAndVerdicts) {
  const auto& d = test::evalTestDataset();
  const fs::path dir = test::freshOutputDir("eval_cli_gt");
  const auto r = eval(d.gtDump, dir / "out");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(says(r, "AP0.8")) << r.output;
  const auto bytes = io::readFileBytes((dir / "out" / "results.json").string());
  const nlohmann::json j = nlohmann::json::parse(bytes.begin(), bytes.end());
  EXPECT_EQ(j.at("format"), "graspscope-eval");
  EXPECT_EQ(j.at("top_k"), 50);
  const double ap = j.at("overall").at("ap").get<double>();
  EXPECT_GT(ap, 60.0);  // percent
  const auto& frames = j.at("scenes").at(0).at("frames");
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].at("accuracy").size(), 50u);
  EXPECT_EQ(frames[0].at("accuracy")[0].size(), 6u);

  // The same numbers as the library, read back through readEvalResults.
  io::EvalRequest q;
  q.dataset = d.root;
  q.dump = d.gtDump;
  std::vector<std::vector<GraspEvalVerdict>> libVerdicts(2);
  const io::EvalRun lib =
      io::evaluateDump(q, [&](int, int frame, const GraspGroup&, const FrameEvaluation& e) {
        libVerdicts.at(static_cast<std::size_t>(frame)) = e.verdicts;
      });
  const io::EvalRun back = io::readEvalResults((dir / "out" / "results.json").string());
  EXPECT_NEAR(back.ap, lib.ap, 1e-12);
  EXPECT_EQ(back.scenes.at(0).frames.at(1).accuracy, lib.scenes.at(0).frames.at(1).accuracy);

  const io::NpyArray acc = io::readNpy((dir / "out" / "results_accuracy.npy").string());
  EXPECT_EQ(acc.shape, (std::vector<std::size_t>{1, 2, 50, 6}));
  const std::vector<double> a = acc.toDouble();
  EXPECT_DOUBLE_EQ(a[(1 * 50 + 9) * 6 + 3], lib.scenes[0].frames[1].accuracy[9][3]);

  // One verdict row per dump row, in the dump's order.
  for (int f = 0; f < 2; ++f) {
    const std::string path =
        io::verdictPath((dir / "out" / "results_verdicts").string(), 0, "kinect", f);
    ASSERT_TRUE(fs::exists(path)) << path;
    const auto verdicts = io::readVerdicts(path);
    const auto& want = libVerdicts[static_cast<std::size_t>(f)];
    EXPECT_EQ(verdicts.size(), io::readGraspGroup(io::dumpPath(d.gtDump, 0, "kinect", f)).size());
    ASSERT_EQ(verdicts.size(), want.size());
    std::size_t evaluated = 0;
    for (std::size_t i = 0; i < verdicts.size(); ++i) {
      const GraspEvalVerdict &v = verdicts[i], &w = want[i];
      evaluated += v.stage == EvalStage::Evaluated ? 1 : 0;
      ASSERT_EQ(v.stage, w.stage) << i;
      ASSERT_EQ(v.outcome, w.outcome) << i;
      ASSERT_EQ(v.score, w.score) << i;
      ASSERT_EQ(v.rank, w.rank) << i;
      ASSERT_EQ(v.object, w.object) << i;
      ASSERT_EQ(v.modelId, w.modelId) << i;
      ASSERT_EQ(v.objectDistance, w.objectDistance) << i;
      ASSERT_EQ(v.innerPoints, w.innerPoints) << i;
      ASSERT_EQ(v.forceClosure, w.forceClosure) << i;
    }
    EXPECT_EQ(evaluated, lib.scenes[0].frames[static_cast<std::size_t>(f)].evaluated);
  }
}

TEST(EvalCli, RefusesAnArrayWithSixteenColumnsNamingTheFile) {
  const fs::path dir = test::freshOutputDir("eval_cli_16");
  const fs::path dump = copyOfGtDump(dir);
  const std::string bad = io::dumpPath(dump.string(), 0, "kinect", 1);
  const std::vector<float> rows(4 * 16, 0.f);
  io::writeNpy(bad, io::DType::Float32, {4, 16}, rows.data());
  const auto r = eval(dump.string(), dir / "out");
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_TRUE(says(r, bad + ": grasp array is")) << r.output;
  EXPECT_TRUE(says(r, "(N, 17)")) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out" / "results.json"));
}

TEST(EvalCli, RefusesANanRowNamingTheFileAndRow) {
  const fs::path dir = test::freshOutputDir("eval_cli_nan");
  const fs::path dump = copyOfGtDump(dir);
  const std::string bad = io::dumpPath(dump.string(), 0, "kinect", 0);
  GraspGroup g = io::readGraspGroup(bad);
  ASSERT_GT(g.size(), 3u);
  g[3].translation.y() = std::numeric_limits<double>::quiet_NaN();
  test::writeFloat32Dump(bad, g);
  const auto r = eval(dump.string(), dir / "out");
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_TRUE(says(r, bad + ": grasp row 3 has a non-finite ty")) << r.output;
}

TEST(EvalCli, AMissingFrameFailsUnlessAskedToScoreItZero) {
  const fs::path dir = test::freshOutputDir("eval_cli_missing");
  const fs::path dump = copyOfGtDump(dir);
  const std::string gone = io::dumpPath(dump.string(), 0, "kinect", 1);
  fs::remove(gone);
  const auto r = eval(dump.string(), dir / "out");
  EXPECT_EQ(r.exitCode, 1) << r.output;
  // Refused up front, before any frame is scored (no progress line, no results).
  EXPECT_TRUE(says(r, "lacks 1 of the 2 frames to evaluate (first: " + gone + ")")) << r.output;
  EXPECT_TRUE(says(r, "--missing-as-empty")) << r.output;
  EXPECT_FALSE(says(r, "eval kinect")) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out" / "results.json"));

  const auto ok = eval(dump.string(), dir / "out", {"--missing-as-empty"});
  ASSERT_EQ(ok.exitCode, 0) << ok.output;
  EXPECT_TRUE(says(ok, gone + " is missing: scored zero")) << ok.output;
  const io::EvalRun run = io::readEvalResults((dir / "out" / "results.json").string());
  const auto& frames = run.scenes.at(0).frames;
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_GT(frames[0].ap, 0.5);
  EXPECT_EQ(frames[1].ap, 0);
  EXPECT_EQ(frames[1].input, 0u);
  EXPECT_NE(frames[1].warning.find(gone), std::string::npos);
  EXPECT_NEAR(run.ap, frames[0].ap / 2, 1e-9);  // the scene's mean over both frames
}

TEST(EvalCli, AnEmptyDumpScoresZeroWithAWarning) {
  const fs::path dir = test::freshOutputDir("eval_cli_empty");
  const fs::path dump = copyOfGtDump(dir);
  const std::string empty = io::dumpPath(dump.string(), 0, "kinect", 0);
  const float none = 0;
  io::writeNpy(empty, io::DType::Float32, {0, 17}, &none);
  const auto r = eval(dump.string(), dir / "out", {"--frames", "0:1"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(says(r, empty + " holds no grasps: scored zero")) << r.output;
  const io::EvalRun run = io::readEvalResults((dir / "out" / "results.json").string());
  ASSERT_EQ(run.scenes.at(0).frames.size(), 1u);
  EXPECT_EQ(run.ap, 0);
  for (const auto& row : run.scenes[0].frames[0].accuracy)
    EXPECT_EQ(row, (std::array<double, 6>{}));
  EXPECT_TRUE(
      io::readVerdicts(io::verdictPath((dir / "out" / "results_verdicts").string(), 0, "kinect", 0))
          .empty());
}

TEST(EvalCli, TwoEvaluationsIntoOneFolderKeepTheirOwnVerdicts) {
  const auto& d = test::evalTestDataset();
  const fs::path dir = test::freshOutputDir("eval_cli_two_runs");
  const fs::path dump = copyOfGtDump(dir);
  // The second dump keeps only the first 5 rows of frame 0, so its verdict file differs.
  const std::string f0 = io::dumpPath(dump.string(), 0, "kinect", 0);
  GraspGroup g = io::readGraspGroup(f0);
  g.resize(5);
  io::writeGraspGroup(f0, g);
  const auto common = std::vector<std::string>{"eval", d.root, "--camera", "kinect"};
  auto run = [&](const std::string& from, const std::string& name) {
    std::vector<std::string> args = common;
    for (const std::string& a :
         {std::string("--dump"), from, std::string("-o"), (dir / "out" / name).string()})
      args.push_back(a);
    return runCli(args);
  };
  ASSERT_EQ(run(d.gtDump, "gt.json").exitCode, 0);
  ASSERT_EQ(run(dump.string(), "cut.json").exitCode, 0);
  const auto gt =
      io::readVerdicts(io::verdictPath((dir / "out" / "gt_verdicts").string(), 0, "kinect", 0));
  const auto cut =
      io::readVerdicts(io::verdictPath((dir / "out" / "cut_verdicts").string(), 0, "kinect", 0));
  EXPECT_EQ(gt.size(), io::readGraspGroup(io::dumpPath(d.gtDump, 0, "kinect", 0)).size());
  EXPECT_EQ(cut.size(), 5u);
  EXPECT_TRUE(fs::exists(dir / "out" / "gt_accuracy.npy"));
  EXPECT_TRUE(fs::exists(dir / "out" / "cut_accuracy.npy"));
}

TEST(EvalCli, CompareSaysWhatChangedAndRefusesRunsThatDiffer) {
  const auto& d = test::evalTestDataset();
  const fs::path dir = test::freshOutputDir("eval_cli_compare");
  const std::string gt = (dir / "gt.json").string(), rnd = (dir / "random.json").string();
  ASSERT_EQ(runCli({"eval", d.root, "--dump", d.gtDump, "--no-verdicts", "-o", gt}).exitCode, 0);
  ASSERT_EQ(runCli({"eval", d.root, "--dump", d.randomDump, "--no-verdicts", "-o", rnd}).exitCode,
            0);
  const std::string out = (dir / "cmp.json").string();
  const auto r = runCli({"compare", gt, rnd, "--json", out, "--seed", "3"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(says(r, "paired bootstrap 95% interval")) << r.output;
  const auto bytes = io::readFileBytes(out);
  const auto j = nlohmann::json::parse(bytes.begin(), bytes.end());
  ASSERT_EQ(j.at("frames").size(), 2u);
  for (const auto& f : j.at("frames")) {
    double lost = 0;
    for (const auto& [cause, v] : f.at("delta_by_cause").items())
      lost += v.get<double>();
    EXPECT_NEAR(f.at("delta").get<double>(), -lost, 1e-9);
    EXPECT_LT(f.at("delta").get<double>(), 0);  // random grasps score below ground truth
  }
  EXPECT_EQ(j.at("overall").at("seed"), 3);
  // Without verdicts there is nothing to match grasp by grasp, and it says which option did it.
  EXPECT_FALSE(j.at("grasps").at("available").get<bool>());
  EXPECT_NE(j.at("grasps").at("missing").get<std::string>().find("--no-verdicts"),
            std::string::npos);
  EXPECT_TRUE(says(r, "evaluated with --no-verdicts")) << r.output;
  EXPECT_EQ(j.at("overall").at("bootstrap_ci95").size(), 2u);
  // The same inputs and seed: the same bytes.
  const std::string again = (dir / "again.json").string();
  ASSERT_EQ(runCli({"compare", gt, rnd, "--json", again, "--seed", "3"}).exitCode, 0);
  EXPECT_EQ(io::readFileBytes(again), bytes);
  // Refused, nothing written: an output that is an input, and runs of different top-K.
  expectUserError(runCli({"compare", gt, rnd, "--json", gt}), "is also an input");
  const std::string top10 = (dir / "top10.json").string();
  ASSERT_EQ(
      runCli({"eval", d.root, "--dump", d.randomDump, "--no-verdicts", "--top", "10", "-o", top10})
          .exitCode,
      0);
  expectUserError(runCli({"compare", gt, top10}), "the top-K differ (50 vs 10)");
}

// Grasp by grasp on graspnetAPI's fixture: a run against itself keeps every ranked grasp and its
// state; against the perturbed dump, every ranked grasp of A is matched or gone and every one
// of B matched or new, and the JSON's counts are the table's.
TEST(EvalCli, CompareMatchesTheRankedGraspsOfBothRuns) {
  GRASPSCOPE_REQUIRE_FIXTURES();
  const fs::path parity = test::fixturesDir() / "eval_parity";
  const fs::path dir = test::freshOutputDir("eval_cli_compare_grasps");
  for (const std::string name : {"gtu", "pert"})
    ASSERT_EQ(runCli({"eval", (parity / "dataset").string(), "--dump",
                      (parity / "dumps" / name).string(), "-o", (dir / (name + ".json")).string()})
                  .exitCode,
              0);
  const auto compare = [&](const std::string& a, const std::string& b) {
    const std::string out = (dir / (a + "_" + b + "_cmp.json")).string();
    const auto r = runCli(
        {"compare", (dir / (a + ".json")).string(), (dir / (b + ".json")).string(), "--json", out});
    EXPECT_EQ(r.exitCode, 0) << r.output;
    const auto bytes = io::readFileBytes(out);
    return nlohmann::json::parse(bytes.begin(), bytes.end()).at("grasps");
  };
  const auto same = compare("gtu", "gtu");
  ASSERT_TRUE(same.at("available").get<bool>());
  EXPECT_EQ(same.at("overall").at("matched"), 100);  // 50 ranked grasps in each of 2 frames
  EXPECT_EQ(same.at("overall").at("changed"), 0);
  EXPECT_EQ(same.at("overall").at("gone"), 0);
  EXPECT_EQ(same.at("overall").at("new"), 0);
  const auto g = compare("gtu", "pert");
  ASSERT_EQ(g.at("frames").size(), 2u);
  for (const auto& f : g.at("frames")) {
    const int matched = f.at("matched"), gone = f.at("gone"), added = f.at("new");
    EXPECT_EQ(matched + gone, 50);
    EXPECT_EQ(matched + added, 50);
    int sum = 0;
    for (const auto& [key, n] : f.at("transitions").items())
      if (key.find("gone") == std::string::npos && key.find("new") == std::string::npos)
        sum += n.get<int>();
    EXPECT_EQ(sum, matched);
  }
  EXPECT_GT(g.at("overall").at("changed").get<int>(), 0);  // 5 mm and 5° move some verdicts

  // The two dump folders themselves, evaluated first: the same comparison; a dump folder
  // without --dataset says what is missing.
  const std::string fromDumps = (dir / "from_dumps.json").string();
  const auto d =
      runCli({"compare", (parity / "dumps/gtu").string(), (parity / "dumps/pert").string(),
              "--dataset", (parity / "dataset").string(), "--json", fromDumps});
  ASSERT_EQ(d.exitCode, 0) << d.output;
  const auto dumpBytes = io::readFileBytes(fromDumps);
  const auto dj = nlohmann::json::parse(dumpBytes.begin(), dumpBytes.end());
  EXPECT_EQ(dj.at("grasps"), g);
  {
    const auto resultBytes = io::readFileBytes((dir / "gtu_pert_cmp.json").string());
    const auto rj = nlohmann::json::parse(resultBytes.begin(), resultBytes.end());
    EXPECT_EQ(dj.at("frames"), rj.at("frames"));
    EXPECT_EQ(dj.at("overall"), rj.at("overall"));
  }
  expectUserError(
      runCli({"compare", (parity / "dumps/gtu").string(), (parity / "dumps/pert").string()}),
      "is a dump folder: --dataset names the dataset to evaluate it on");

  // The report: the page, the JSON beside it (the same as --json), both runs' pictures of the
  // frame that changed most, its pairs; a report folder that is a file is refused.
  const fs::path report = dir / "report";
  const auto r = runCli({"compare", (dir / "gtu.json").string(), (dir / "pert.json").string(), "-o",
                         report.string(), "--frames-shown", "1", "--width", "400"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const auto page = io::readFileBytes((report / "index.html").string());
  const std::string html(page.begin(), page.end());
  EXPECT_NE(html.find("The frames that changed most"), std::string::npos);
  EXPECT_NE(html.find("scene 0, frame 1"), std::string::npos);  // −63.38, the larger change
  EXPECT_EQ(html.find("scene 0, frame 0:"), std::string::npos);
  EXPECT_EQ(io::readFileBytes((report / "comparison.json").string()),
            io::readFileBytes((dir / "gtu_pert_cmp.json").string()));
  for (const char* run : {"a", "b"}) {
    const io::PngImage png = io::readPng(
        (report / "frames" / (std::string("scene_0000_kinect_0001_") + run + ".png")).string());
    EXPECT_EQ(png.width, 400);
  }
  expectUserError(runCli({"compare", (dir / "gtu.json").string(), (dir / "pert.json").string(),
                          "-o", (dir / "gtu.json").string()}),
                  "is a file; -o names the report folder");
}

TEST(EvalCli, RefusesADatasetRootThatIsNotThere) {
  const fs::path dir = test::freshOutputDir("eval_cli_no_root");
  const std::string root = (dir / "nowhere").string();
  const auto r = runCli({"eval", root, "--dump", test::evalTestDataset().gtDump, "-o",
                         (dir / "results.json").string()});
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_TRUE(says(r, root + ": is not a dataset root")) << r.output;
  const auto noDump = eval((dir / "no_dump").string(), dir);
  EXPECT_EQ(noDump.exitCode, 1) << noDump.output;
  EXPECT_TRUE(says(noDump, (dir / "no_dump").string() + ": is not a folder of predictions"))
      << noDump.output;
}

}  // namespace
}  // namespace graspscope
