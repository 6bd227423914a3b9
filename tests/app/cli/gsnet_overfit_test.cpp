// graspscope: tests/app/cli/gsnet_overfit_test.cpp — the training pipeline can learn: GSNet
// overfits one synthetic frame through the real path (synth → dataset loader → labels → loss →
// Adam → checkpoint → train --evaluate). A pipeline bug (labels misaligned with points, a
// wrong gradient, seeds matched to the wrong label view) shows up here as a plateau.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "io/formats/atomic_file.h"
#include "tests/support/cli_runner.h"
#include "tests/support/test_paths.h"

namespace graspscope {
namespace {
namespace fs = std::filesystem;
using test::runCli;
using test::says;

/// Rows of losses.csv as numbers (header skipped).
std::vector<std::vector<double>> readLosses(const fs::path& file) {
  const auto bytes = io::readFileBytes(file.string());
  std::istringstream in(std::string(bytes.begin(), bytes.end()));
  std::string line;
  std::getline(in, line);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::istringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');)
      row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

/// The number after `label` in the CLI's output, or −1.
double numberAfter(const std::string& text, const std::string& label) {
  const std::size_t at = text.find(label);
  if (at == std::string::npos) return -1;
  return std::atof(text.c_str() + at + label.size());
}

TEST(GsnetOverfit, OneSyntheticFrameIsLearned) {
  const fs::path dir = test::freshOutputDir("gsnet_overfit");
  const std::string data = (dir / "data").string(), model = (dir / "model").string();
  auto r = runCli({"synth", "--out", data, "--scenes", "1", "--frames", "1", "--camera", "kinect",
                   "--models", "6", "--objects", "4:4", "--sdf-dim", "40"});
  ASSERT_EQ(r.exitCode, 0) << r.output;

  // Small width, the reference's 15,000 points (sparser clouds leave the stride-1 convolutions
  // without neighbours and learn far slower), every step a fresh draw of the same frame.
  r = runCli({"train", data, "--out", model, "--scenes", "0", "--repeat", "250", "--epochs", "1",
              "--batch", "1", "--lr", "0.003", "--no-augment", "--seed", "1"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const auto rows = readLosses(fs::path(model) / "losses.csv");
  ASSERT_EQ(rows.size(), 250u);
  // Columns: epoch, step, total, objectness, graspness, view, score, width, rank, objectness_acc.
  auto mean = [&](std::size_t from, std::size_t col) {
    double s = 0;
    for (std::size_t i = from; i < from + 10; ++i)
      s += rows[i][col];
    return s / 10;
  };
  // Against the loss at initialisation (step 0), not an early mean: the first steps fall fast.
  const double firstGraspness = rows[0][4], lastGraspness = mean(rows.size() - 10, 4);
  const double firstScore = rows[0][6], lastScore = mean(rows.size() - 10, 6);
  const double lastAccuracy = mean(rows.size() - 10, 9);
  std::printf("objectness accuracy %.4f; graspness loss %.4f -> %.4f; score loss %.4f -> %.4f\n",
              lastAccuracy, firstGraspness, lastGraspness, firstScore, lastScore);
  EXPECT_GE(lastAccuracy, 0.99);
  EXPECT_LT(lastGraspness, 0.05 * firstGraspness);
  EXPECT_LT(lastScore, 0.05 * firstScore);

  // The checkpoint in eval mode (running BatchNorm statistics, argmax views) agrees.
  r = runCli({"train", data, "--out", model, "--scenes", "0", "--evaluate"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const double accuracy = numberAfter(r.output, "objectness accuracy ");
  EXPECT_GE(accuracy, 99.0) << r.output;
  EXPECT_LT(numberAfter(r.output, "graspness "), 0.05 * firstGraspness) << r.output;
  // Argmax views in eval mode score a little worse than the sampled views trained on.
  EXPECT_LT(numberAfter(r.output, "score "), 0.1 * firstScore) << r.output;
}

}  // namespace
}  // namespace graspscope
