// graspscope: tests/app/cli/gsnet_cli_test.cpp — GSNet's verbs end to end: train (resumable, with
// loss curves), train --evaluate, detect with the shipped model, render --model, and the
// errors for model files that cannot be used.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "io/formats/atomic_file.h"
#include "io/formats/grasp_files.h"
#include "io/formats/prediction_bundle.h"
#include "tests/io/dataset/eval_test_dataset.h"
#include "tests/support/cli_runner.h"
#include "tests/support/test_paths.h"

namespace graspscope {
namespace {
namespace fs = std::filesystem;
using test::runCli;

using test::says;

const fs::path kShippedModel = fs::path(GRASPSCOPE_SOURCE_DIR) / "assets/models/gsnet_small.pt";

TEST(GsnetCli, TrainWritesCheckpointsAndCurvesAndResumes) {
  const auto& d = test::evalTestDataset();
  const fs::path out = test::freshOutputDir("gsnet_cli_train") / "model";
  const std::vector<std::string> base = {"train", d.root,     "--out", out.string(), "--scenes",
                                         "0",     "--points", "2048",  "--batch",    "2"};
  auto args = base;
  args.insert(args.end(), {"--epochs", "1", "--validate-every", "1", "--validate-scenes", "0"});
  auto r = runCli(args);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  for (const char* f : {"model.pt", "last.pt", "epoch_01.pt", "losses.csv", "losses.png",
                        "validation.csv", "validation.png"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  EXPECT_TRUE(says(r, "held-out loss")) << r.output;
  auto lines = [&out](const char* name) {
    const auto b = io::readFileBytes((out / name).string());
    return std::count(b.begin(), b.end(), '\n');
  };
  EXPECT_EQ(lines("validation.csv"), 2);  // header + epoch 1
  const auto csv = io::readFileBytes((out / "losses.csv").string());
  const std::string text(csv.begin(), csv.end());
  EXPECT_EQ(text.rfind("epoch,step,total,objectness,graspness,view,score,width,rank", 0), 0u);

  // Two epochs now: resumes after the first (its curve rows are kept), writes the second.
  args = base;
  args.insert(args.end(), {"--epochs", "2", "--validate-every", "1", "--validate-scenes", "0"});
  r = runCli(args);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(fs::exists(out / "epoch_02.pt"));
  EXPECT_EQ(lines("validation.csv"), 3);  // epoch 1 kept, epoch 2 appended
  const auto csv2 = io::readFileBytes((out / "losses.csv").string());
  EXPECT_GT(csv2.size(), csv.size());
  EXPECT_EQ(std::string(csv2.begin(), csv2.begin() + static_cast<long>(csv.size())), text);

  r = runCli(
      {"train", d.root, "--out", out.string(), "--scenes", "0", "--points", "2048", "--evaluate"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(says(r, "ranking error: point")) << r.output;

  // Held-out scenes that do not exist, or a negative period, are refused before training.
  args = base;
  args.insert(args.end(), {"--epochs", "3", "--validate-every", "1", "--validate-scenes", "7:9"});
  r = runCli(args);
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_TRUE(says(r, "--validate-scenes")) << r.output;
  args = base;
  args.insert(args.end(), {"--epochs", "3", "--validate-every", "-1"});
  r = runCli(args);
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_FALSE(fs::exists(out / "epoch_03.pt"));

  // Another width cannot resume these checkpoints.
  args = base;
  args.insert(args.end(), {"--epochs", "3", "--width", "paper"});
  r = runCli(args);
  EXPECT_NE(r.exitCode, 0);
  EXPECT_TRUE(says(r, "last.pt")) << r.output;
}

TEST(GsnetCli, TrainStopsAfterStepsAndResumesInsideTheEpoch) {
  const auto& d = test::evalTestDataset();
  const fs::path out = test::freshOutputDir("gsnet_cli_train_steps") / "model";
  const std::vector<std::string> base = {
      "train", d.root,    "--out", out.string(), "--scenes", "0",        "--points",
      "2048",  "--batch", "1",     "--repeat",   "2",        "--epochs", "1"};
  auto csvRows = [&out] {
    const auto b = io::readFileBytes((out / "losses.csv").string());
    return std::count(b.begin(), b.end(), '\n') - 1;
  };
  auto args = base;
  args.insert(args.end(), {"--stop-after-steps", "1"});
  auto r = runCli(args);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(says(r, "epoch 1 step 1")) << r.output;
  EXPECT_TRUE(fs::exists(out / "last.pt"));
  EXPECT_TRUE(fs::exists(out / "model.pt"));
  EXPECT_FALSE(fs::exists(out / "epoch_01.pt"));  // the epoch is not finished
  EXPECT_EQ(csvRows(), 1);

  r = runCli(base);  // continues at step 2; the curve gets each step once
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(says(r, "resuming epoch 1 at step 2")) << r.output;
  EXPECT_TRUE(fs::exists(out / "epoch_01.pt"));
  const auto rows = csvRows();
  EXPECT_GE(rows, 2);
  const auto csv = io::readFileBytes((out / "losses.csv").string());
  const std::string text(csv.begin(), csv.end());
  EXPECT_EQ(text.find("\n0,0,"), text.rfind("\n0,0,")) << text;  // step 0 once

  // --init needs a model that exists.
  args = base;
  args.insert(args.end(), {"--no-resume", "--init", (out / "missing.pt").string()});
  r = runCli(args);
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_TRUE(says(r, "missing.pt")) << r.output;
}

TEST(GsnetCli, DetectWithTheShippedModelWritesABundleAndGrasps) {
  ASSERT_TRUE(fs::exists(kShippedModel)) << kShippedModel;
  const auto& d = test::evalTestDataset();
  const fs::path dir = test::freshOutputDir("gsnet_cli_detect");
  const auto r = runCli({"detect", d.root, "--scene", "0", "--frame", "1", "-o",
                         (dir / "b.npz").string(), "--grasps", (dir / "g.npy").string()});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const io::PredictionBundle b = io::readPredictionBundle((dir / "b.npz").string());
  EXPECT_EQ(b.points.size(), 15000u);
  EXPECT_EQ(b.graspness.size(), 15000u);
  EXPECT_EQ(b.objectness.size(), 15000u);
  EXPECT_LE(b.seeds.size(), 1024u);
  EXPECT_EQ(b.viewScores.size(), b.seeds.size() * 300);
  EXPECT_EQ(b.grasps.size(), b.seeds.size());
  EXPECT_EQ(io::readGraspGroup((dir / "g.npy").string()).size(), b.grasps.size());
  for (const Grasp& g : b.grasps) {
    EXPECT_GE(g.width, 0.0);
    EXPECT_LE(static_cast<float>(g.width), 0.1f);  // clamped in float32, like GSNet
  }
  // The model found graspable points on the scene's objects (it was trained on other scenes).
  EXPECT_GT(b.seeds.size(), 100u) << r.output;
  EXPECT_EQ(r.output.find("median z"), std::string::npos) << "a camera-frame cloud: no warning";
  // A cloud in a table frame (z up) runs, with a warning that says why it finds little.
  const auto table = runCli({"detect", "builtin:tabletop", "-o", (dir / "t.npz").string()});
  ASSERT_EQ(table.exitCode, 0) << table.output;
  EXPECT_NE(table.output.find("median z is 0.0"), std::string::npos) << table.output;

  const auto pic = runCli({"render", d.root, "--scene", "0", "--frame", "1", "--model", "default",
                           "--color", "graspness_pred", "-o", (dir / "pred.png").string()});
  ASSERT_EQ(pic.exitCode, 0) << pic.output;
  EXPECT_TRUE(fs::exists(dir / "pred.png"));
}

TEST(GsnetCli, ModelFilesThatCannotBeUsedAreNamed) {
  const auto& d = test::evalTestDataset();
  const fs::path dir = test::freshOutputDir("gsnet_cli_bad_model");
  const std::string missing = (dir / "missing.pt").string();
  auto r = runCli({"detect", d.root, "--model", missing, "-o", (dir / "b.npz").string()});
  EXPECT_NE(r.exitCode, 0);
  EXPECT_TRUE(says(r, missing)) << r.output;

  const std::string corrupt = (dir / "corrupt.pt").string();
  io::writeFileAtomic(corrupt, std::string("this is not a model, just bytes\n"));
  r = runCli({"detect", d.root, "--model", corrupt, "-o", (dir / "b.npz").string()});
  EXPECT_NE(r.exitCode, 0);
  EXPECT_TRUE(says(r, corrupt)) << r.output;
  EXPECT_FALSE(fs::exists(dir / "b.npz"));

  r = runCli({"render", d.root, "--model", corrupt, "-o", (dir / "p.png").string()});
  EXPECT_NE(r.exitCode, 0);
  EXPECT_TRUE(says(r, corrupt)) << r.output;
  EXPECT_FALSE(fs::exists(dir / "p.png"));
}

}  // namespace
}  // namespace graspscope
