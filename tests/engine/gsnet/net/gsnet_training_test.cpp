// graspscope: tests/engine/gsnet/net/gsnet_training_test.cpp — train(), checkpoints, resume,
// evaluate().
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>

#include "engine/gsnet/gsnet_api.h"
#include "engine/gsnet/net/gsnet_model.h"
#include "tests/engine/gsnet/net/gsnet_synthetic.h"

extern "C" const graspscope::gsnet::GsnetPluginApi* graspscopeGsnetPlugin();

namespace graspscope::gsnet {
namespace {
namespace fs = std::filesystem;

const GsnetPluginApi& api() {
  return *graspscopeGsnetPlugin();
}

fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("graspscope_pipe_" + name);
  fs::remove_all(dir);
  return dir;
}

// A fixed tiny training set: the source ignores the epoch seed (no augmentation).
SampleSource fixedSource(int count, int points) {
  auto set = std::make_shared<std::vector<TrainingSample>>();
  for (int i = 0; i < count; ++i)
    set->push_back(testing::boxScene(100 + i, points));
  return [set](std::size_t index, std::uint64_t) { return (*set)[index % set->size()]; };
}

TrainRequest smallRequest(const fs::path& dir, std::size_t samples, int epochs, int batch) {
  TrainRequest r;
  r.outDir = dir.string();
  r.samples = samples;
  r.epochs = epochs;
  r.batch = batch;
  r.width = "small";
  r.resume = false;
  r.seed = 3;
  return r;
}

std::set<std::string> filesIn(const fs::path& dir) {
  std::set<std::string> names;
  if (fs::exists(dir))
    for (const auto& e : fs::directory_iterator(dir))
      names.insert(e.path().filename().string());
  return names;
}

void expectSameWeights(const std::string& a, const std::string& b) {
  GsnetNet na = loadGsnet(a), nb = loadGsnet(b);
  const auto pa = na->named_parameters(), pb = nb->named_parameters();
  for (const auto& kv : pa)
    EXPECT_TRUE(kv.value().equal(pb[kv.key()])) << kv.key();
  const auto ba = na->named_buffers(), bb = nb->named_buffers();
  for (const auto& kv : ba)
    EXPECT_TRUE(kv.value().equal(bb[kv.key()])) << kv.key();
}

TEST(GsnetTrain, ShortRunLowersEveryLossTerm) {
  const fs::path dir = freshDir("train_lowers");
  TrainRequest request = smallRequest(dir, 4, 12, 2);  // 24 steps… see kSteps
  request.learningRate = 2e-3;
  std::vector<LossReport> steps;
  TrainCallbacks callbacks;
  callbacks.onStep = [&](int, std::size_t, std::size_t, const LossReport& r) {
    steps.push_back(r);
  };
  const auto t0 = std::chrono::steady_clock::now();
  api().train(request, fixedSource(4, 1500), callbacks);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(steps.size(), 24u);
  auto mean = [&](std::size_t from, double LossReport::*term) {
    double sum = 0;
    for (std::size_t i = from; i < from + 6; ++i)
      sum += steps[i].*term;
    return sum / 6;
  };
  const std::pair<const char*, double LossReport::*> terms[] = {
      {"total", &LossReport::total},         {"objectness", &LossReport::objectness},
      {"graspness", &LossReport::graspness}, {"view", &LossReport::view},
      {"score", &LossReport::score},         {"width", &LossReport::width}};
  for (const auto& [name, term] : terms) {
    const double first = mean(0, term), last = mean(steps.size() - 6, term);
    std::printf("%-10s first %.4f last %.4f\n", name, first, last);
    EXPECT_TRUE(std::isfinite(first) && std::isfinite(last)) << name;
    EXPECT_LT(last, first) << name;
  }
  std::printf("%zu steps in %.1f s\n", steps.size(), s);
  fs::remove_all(dir);
}

TEST(GsnetTrain, CheckpointsAtomicAndResumeRepeatsUninterruptedRun) {
  const SampleSource source = fixedSource(2, 1200);
  const fs::path a = freshDir("train_full"), b = freshDir("train_resumed");
  api().train(smallRequest(a, 2, 2, 1), source, {});
  EXPECT_EQ(filesIn(a),
            (std::set<std::string>{"epoch_01.pt", "epoch_02.pt", "last.pt", "model.pt"}));
  api().train(smallRequest(b, 2, 1, 1), source, {});
  EXPECT_EQ(filesIn(b), (std::set<std::string>{"epoch_01.pt", "last.pt", "model.pt"}));
  TrainRequest resumed = smallRequest(b, 2, 2, 1);
  resumed.resume = true;
  std::vector<int> epochs;
  TrainCallbacks callbacks;
  callbacks.onEpoch = [&](int epoch, const LossReport&) { epochs.push_back(epoch); };
  api().train(resumed, source, callbacks);
  EXPECT_EQ(epochs, std::vector<int>{1});  // continued at the second epoch (0-based 1)
  EXPECT_EQ(filesIn(b), filesIn(a));
  EXPECT_EQ(api().describe((b / "model.pt").string()).epochs, 2);
  EXPECT_EQ(api().describe((b / "epoch_01.pt").string()).epochs, 1);
  // Deterministic setup (reseeded RNGs per epoch, Adam state restored): bit-identical weights.
  expectSameWeights((a / "model.pt").string(), (b / "model.pt").string());
  expectSameWeights((a / "last.pt").string(), (b / "last.pt").string());

  // Held-out evaluation of the result.
  LossReport mean;
  double viewRank = -1;
  api().evaluate((a / "model.pt").string(), source, 2, mean, viewRank, 0);
  EXPECT_TRUE(std::isfinite(mean.total));
  EXPECT_GT(mean.total, 0.0);
  EXPECT_GE(viewRank, 0.0);
  EXPECT_LE(viewRank, 1.0);

  // Resuming with other widths names the checkpoint.
  TrainRequest paper = resumed;
  paper.width = "paper";
  paper.epochs = 3;
  try {
    api().train(paper, source, {});
    ADD_FAILURE() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find((b / "last.pt").string()), std::string::npos) << e.what();
  }
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(GsnetTrain, StopMidEpochSavesTheStepsAndResumesThereBitIdentically) {
  const SampleSource source = fixedSource(3, 1000);
  const fs::path full = freshDir("train_stop_full"), cut = freshDir("train_stop_cut");
  api().train(smallRequest(full, 3, 2, 1), source, {});  // 2 epochs × 3 steps

  // Stopped before the 2nd step of the 1st epoch: that one step is kept, as last.pt and model.pt
  // without an epoch file.
  int stepsDone = 0, epochsDone = 0;
  std::vector<std::pair<int, std::size_t>> saved;
  TrainCallbacks callbacks;
  callbacks.onStep = [&](int, std::size_t, std::size_t, const LossReport&) { ++stepsDone; };
  callbacks.onEpoch = [&](int, const LossReport&) { ++epochsDone; };
  callbacks.onCheckpoint = [&](int e, std::size_t next) { saved.emplace_back(e, next); };
  callbacks.stopRequested = [&] { return stepsDone >= 1; };
  api().train(smallRequest(cut, 3, 2, 1), source, callbacks);
  EXPECT_EQ(stepsDone, 1);
  EXPECT_EQ(epochsDone, 0);
  EXPECT_EQ(filesIn(cut), (std::set<std::string>{"last.pt", "model.pt"}));
  EXPECT_EQ(saved, (std::vector<std::pair<int, std::size_t>>{{0, 1}}));
  EXPECT_EQ(api().describe((cut / "model.pt").string()).epochs, 0);

  // Resumed with a mid-epoch checkpoint every 2 steps: continues at step 1 of epoch 0 and ends
  // with the weights, Adam state and epoch means of the uninterrupted run.
  TrainRequest resumed = smallRequest(cut, 3, 2, 1);
  resumed.resume = true;
  resumed.checkpointEvery = 2;
  std::vector<std::pair<int, std::size_t>> steps;
  std::vector<double> means;
  TrainCallbacks more;
  more.onStep = [&](int e, std::size_t s, std::size_t, const LossReport&) {
    steps.emplace_back(e, s);
  };
  more.onEpoch = [&](int, const LossReport& m) { means.push_back(m.total); };
  saved.clear();
  more.onCheckpoint = [&](int e, std::size_t next) { saved.emplace_back(e, next); };
  api().train(resumed, source, more);
  EXPECT_EQ(steps,
            (std::vector<std::pair<int, std::size_t>>{{0, 1}, {0, 2}, {1, 0}, {1, 1}, {1, 2}}));
  // Two steps after resuming is the epoch's end (an epoch file, not a mid-epoch one); then
  // epoch 1's 2nd step.
  EXPECT_EQ(saved, (std::vector<std::pair<int, std::size_t>>{{1, 2}}));
  EXPECT_EQ(filesIn(cut), filesIn(full));
  expectSameWeights((full / "model.pt").string(), (cut / "model.pt").string());
  expectSameWeights((full / "last.pt").string(), (cut / "last.pt").string());
  expectSameWeights((full / "epoch_01.pt").string(), (cut / "epoch_01.pt").string());
  ASSERT_EQ(means.size(), 2u);
  EXPECT_TRUE(std::isfinite(means[0]) && means[0] > 0);

  fs::remove_all(full);
  fs::remove_all(cut);
}

TEST(GsnetTrain, MidEpochCheckpointRefusesAnotherEpochSize) {
  const SampleSource source = fixedSource(4, 1000);
  const fs::path dir = freshDir("train_epoch_size");
  int stepsDone = 0;
  TrainCallbacks callbacks;
  callbacks.onStep = [&](int, std::size_t, std::size_t, const LossReport&) { ++stepsDone; };
  callbacks.stopRequested = [&] { return stepsDone >= 2; };
  api().train(smallRequest(dir, 4, 1, 1), source, callbacks);  // stopped at step 2 of 4
  TrainRequest other = smallRequest(dir, 4, 1, 2);             // 2 steps per epoch
  other.resume = true;
  try {
    api().train(other, source, {});
    ADD_FAILURE() << "no throw";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find((dir / "last.pt").string()), std::string::npos) << what;
    EXPECT_NE(what.find("step 2 of 4"), std::string::npos) << what;
  }
  fs::remove_all(dir);
}

TEST(GsnetTrain, InitWeightsStartFromAModel) {
  const SampleSource source = fixedSource(2, 1000);
  const fs::path a = freshDir("train_init_a"), b = freshDir("train_init_b");
  api().train(smallRequest(a, 2, 1, 1), source, {});
  // With learning rate 0 the parameters stay where they started: a's with --init, random
  // ones without (BatchNorm statistics move in training mode, so only parameters compare).
  auto sameParameters = [](const fs::path& x, const fs::path& y) {
    GsnetNet nx = loadGsnet(x.string()), ny = loadGsnet(y.string());
    const auto py = ny->named_parameters();
    for (const auto& kv : nx->named_parameters())
      if (!kv.value().equal(py[kv.key()])) return false;
    return true;
  };
  TrainRequest fromA = smallRequest(b, 2, 1, 1);
  fromA.learningRate = 0;
  fromA.seed = 11;  // another initialisation than a's
  fromA.initWeights = (a / "model.pt").string();
  api().train(fromA, source, {});
  EXPECT_EQ(api().describe((b / "model.pt").string()).epochs, 1);
  EXPECT_TRUE(sameParameters(a / "model.pt", b / "model.pt"));
  fromA.initWeights.clear();
  api().train(fromA, source, {});
  EXPECT_FALSE(sameParameters(a / "model.pt", b / "model.pt"));
  // A model of other widths is refused, naming it.
  TrainRequest paper = smallRequest(freshDir("train_init_c"), 2, 1, 1);
  paper.width = "paper";
  paper.initWeights = (a / "model.pt").string();
  try {
    api().train(paper, source, {});
    ADD_FAILURE() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find((a / "model.pt").string()), std::string::npos) << e.what();
  }
  fs::remove_all(a);
  fs::remove_all(b);
  fs::remove_all(freshDir("train_init_c"));
}

// Measurement (run with --gtest_also_run_disabled_tests): seconds per training step at the
// small width with 15,000 points, batch 4 and batch 1.
TEST(GsnetTrainTiming, DISABLED_SmallWidth15kStep) {
  for (int batch : {4, 1}) {
    const fs::path dir = freshDir("train_timing");
    const SampleSource source = fixedSource(4, 15000);
    std::vector<double> stamps;
    TrainCallbacks callbacks;
    callbacks.onStep = [&](int, std::size_t, std::size_t, const LossReport&) {
      stamps.push_back(
          std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
              .count());
    };
    api().train(smallRequest(dir, 4 * batch, 1, batch), source, callbacks);
    // The first step includes the network build; report the later ones.
    std::printf("batch %d: %.2f s per step (steps 2..%zu)\n", batch,
                (stamps.back() - stamps.front()) / static_cast<double>(stamps.size() - 1),
                stamps.size());
    fs::remove_all(dir);
  }
}

// The paper width trains too (slowly): two steps of batch 1 at 15,000 points.
TEST(GsnetTrainTiming, DISABLED_PaperWidth15kStep) {
  const fs::path dir = freshDir("train_paper");
  TrainRequest request = smallRequest(dir, 2, 1, 1);
  request.width = "paper";
  std::vector<double> stamps;
  TrainCallbacks callbacks;
  callbacks.onStep = [&](int, std::size_t, std::size_t, const LossReport& r) {
    stamps.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count());
    std::printf("paper step: total %.3f\n", r.total);
  };
  api().train(request, fixedSource(1, 15000), callbacks);
  std::printf("paper width batch 1: %.2f s per step\n", stamps.back() - stamps.front());
  EXPECT_EQ(api().describe((dir / "model.pt").string()).width, "paper");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace graspscope::gsnet
