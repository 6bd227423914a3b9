// graspscope: app/train_verb.cpp — `graspscope train`: GSNet on a dataset's training scenes,
// with a progress bar, loss curves (CSV + PNG) and resumable per-epoch checkpoints.
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "app/cli_support.h"
#include "app/gsnet_plugin.h"
#include "app/verbs.h"
#include "engine/color/colormap.h"
#include "engine/core/error.h"
#include "engine/core/log.h"
#include "engine/core/progress.h"
#include "engine/image/line_plot.h"
#include "io/atomic_file.h"
#include "io/eval_results.h"
#include "io/gsnet_training_data.h"
#include "io/png_io.h"

namespace graspscope::app {
namespace {
namespace fs = std::filesystem;

std::atomic<bool> gStop{false};
extern "C" void onInterrupt(int) {
  gStop = true;
}

struct TrainOptions {
  std::string dataset, camera = "kinect", out, scenes, width = "small";
  int epochs = 10, batch = 4, repeat = 1;
  std::size_t points = 15000;
  double learningRate = 1e-3;
  bool noResume = false, noAugment = false, evaluate = false;
  std::uint64_t seed = 1;
};

gsnet::TrainingSample toTrainingSample(io::GsnetSample&& s) {
  gsnet::TrainingSample t;
  t.points = std::move(s.points);
  t.graspness = std::move(s.graspness);
  t.objectness = std::move(s.objectness);
  for (auto& o : s.objects)
    t.objects.push_back({o.pose, std::move(o.points), std::move(o.scores), std::move(o.widths)});
  return t;
}

/// The scenes to train on (or, with --evaluate, to test on): --scenes, else the dataset's
/// "train" ("test") split, else every scene.
std::vector<int> trainingScenes(const TrainOptions& o, const io::GraspNetLayout& layout) {
  if (!o.scenes.empty()) return parseSelection(o.scenes, layout.scenes(), "--scenes");
  const std::string split = o.evaluate ? "test" : "train";
  for (const auto& s : io::datasetSplits(o.dataset, layout.scenes()))
    if (s.name == split && !s.scenes.empty()) return s.scenes;
  return layout.scenes();
}

/// --evaluate: the model's losses and ranking errors on held-out frames, no training.
void runEvaluate(const TrainOptions& o, io::GsnetTrainingData& data,
                 const std::vector<int>& scenes) {
  const std::string model = resolveModelPath((fs::path(o.out) / "model.pt").string());
  const gsnet::SampleSource source = [&data](std::size_t i, std::uint64_t seed) {
    return toTrainingSample(data.sample(i, seed, false));
  };
  gsnet::LossReport mean;
  double viewRank = 0;
  try {
    gsnetPlugin().evaluate(model, source, data.size(), mean, viewRank);
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw Error(e.what());
  }
  std::string ids;
  for (int s : scenes)
    ids += (ids.empty() ? "" : ",") + std::to_string(s);
  std::printf(
      "held-out scenes %s (%zu frames), %s:\n  loss %.4f (objectness %.4f, graspness %.4f, view "
      "%.4f, score %.4f, width %.4f)\n  objectness accuracy %.2f %%\n  ranking error: point "
      "%.4f, view %.4f\n",
      ids.c_str(), data.size(), model.c_str(), mean.total, mean.objectness, mean.graspness,
      mean.view, mean.score, mean.width, 100.0 * mean.objectnessAccuracy, mean.rankError,
      viewRank);
}


const char* kLossNames[] = {"total", "objectness", "graspness",     "view",
                            "score", "width",      "rank", "objectness_acc"};
/// losses.csv written before objectness_acc was logged has one column less.
constexpr std::size_t kOldColumns = 2 + std::size(kLossNames) - 1;

std::vector<double> lossValues(const gsnet::LossReport& l) {
  return {l.total, l.objectness, l.graspness, l.view,
          l.score, l.width,      l.rankError, l.objectnessAccuracy};
}

/// Rewrites losses.csv and losses.png (atomically) from every step so far.
void writeCurves(const fs::path& dir, const std::vector<std::vector<double>>& rows) {
  std::string csv = "epoch,step";
  for (const char* n : kLossNames)
    csv += std::string(",") + n;
  csv += "\n";
  std::vector<PlotSeries> series(std::size(kLossNames));
  for (std::size_t k = 0; k < series.size(); ++k)
    series[k].color = colormap(ColormapId::Categorical).category(static_cast<int>(k) + 1);
  for (const auto& r : rows) {
    char line[64];
    std::snprintf(line, sizeof line, "%.0f,%.0f", r[0], r[1]);
    csv += line;
    for (std::size_t k = 2; k < r.size(); ++k) {
      std::snprintf(line, sizeof line, ",%.6g", r[k]);
      csv += line;
      series[k - 2].values.push_back(r[k]);
    }
    csv += "\n";
  }
  io::writeFileAtomic((dir / "losses.csv").string(), csv);
  io::writePng((dir / "losses.png").string(), plotLogSeries(series));
}

std::vector<std::vector<double>> readCurves(const fs::path& file) {
  std::vector<std::vector<double>> rows;
  if (!fs::exists(file)) return rows;
  const auto bytes = io::readFileBytes(file.string());
  std::string text(bytes.begin(), bytes.end()), line;
  std::size_t start = text.find('\n');
  while (start != std::string::npos && start + 1 < text.size()) {
    const std::size_t end = text.find('\n', start + 1);
    line = text.substr(start + 1, end - start - 1);
    std::vector<double> r;
    std::size_t p = 0;
    while (p <= line.size()) {
      const std::size_t q = std::min(line.find(',', p), line.size());
      r.push_back(std::atof(line.substr(p, q - p).c_str()));
      p = q + 1;
    }
    if (r.size() == kOldColumns) r.push_back(std::nan(""));
    if (r.size() == 2 + std::size(kLossNames)) rows.push_back(r);
    start = end;
  }
  return rows;
}

void runTrain(const TrainOptions& o) {
  if (!io::GraspNetLayout::looksLikeDataset(o.dataset))
    throw Error(o.dataset, "is not a dataset root in the GraspNet layout (scenes/, models/)");
  if (o.width != "small" && o.width != "paper") throw Error("--width must be small or paper");
  if (o.epochs < 1 || o.batch < 1 || o.repeat < 1 || o.points < 1024)
    throw Error("--epochs, --batch and --repeat must be positive and --points at least 1024");
  const io::GraspNetLayout layout(o.dataset);
  const std::vector<int> scenes = trainingScenes(o, layout);
  io::GsnetTrainingOptions to;
  to.numPoints = o.points;
  auto data = std::make_shared<io::GsnetTrainingData>(o.dataset, o.camera, scenes, to);
  if (o.evaluate) return runEvaluate(o, *data, scenes);
  const bool augment = !o.noAugment;
  // --repeat K: every frame K times per epoch, each time with its own draw (the index picks
  // the frame, the seed mixes in which repetition it is).
  const std::size_t frames = data->size();
  const gsnet::SampleSource source = [data, augment, frames](std::size_t i, std::uint64_t seed) {
    return toTrainingSample(data->sample(i % frames, seed + 0x9E3779B97F4A7C15ull * (i / frames),
                                         augment));
  };
  fs::create_directories(o.out);
  gsnet::TrainRequest q;
  q.outDir = o.out;
  q.samples = frames * static_cast<std::size_t>(o.repeat);
  q.epochs = o.epochs;
  q.batch = o.batch;
  q.learningRate = o.learningRate;
  q.width = o.width;
  q.resume = !o.noResume;
  q.seed = o.seed;
  std::vector<std::vector<double>> rows =
      q.resume ? readCurves(fs::path(o.out) / "losses.csv") : std::vector<std::vector<double>>{};
  const std::size_t stepsPerEpoch = (q.samples + q.batch - 1) / q.batch;
  std::unique_ptr<Progress> progress;
  gsnet::TrainCallbacks cb;
  cb.onStep = [&](int epoch, std::size_t step, std::size_t steps, const gsnet::LossReport& l) {
    if (!progress)
      progress = std::make_unique<Progress>("epoch " + std::to_string(epoch + 1), steps);
    progress->advance();
    std::vector<double> r = {double(epoch), double(step)};
    for (double v : lossValues(l))
      r.push_back(v);
    rows.push_back(r);
  };
  cb.onEpoch = [&](int epoch, const gsnet::LossReport& m) {
    if (progress) progress->finish();
    progress.reset();
    writeCurves(o.out, rows);
    Log::info("epoch " + std::to_string(epoch + 1) + ": loss " + std::to_string(m.total) +
              " (view " + std::to_string(m.view) + ", score " + std::to_string(m.score) +
              ", rank error " + std::to_string(m.rankError) + "); checkpoint in " + o.out);
  };
  cb.stopRequested = [] { return gStop.load(); };
  std::signal(SIGINT, onInterrupt);
  std::signal(SIGTERM, onInterrupt);
  Log::info("training on " + std::to_string(q.samples) + " frames of " +
            std::to_string(scenes.size()) + " scene(s), " + std::to_string(stepsPerEpoch) +
            " steps per epoch, width " + o.width);
  try {
    gsnetPlugin().train(q, source, cb);
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw Error(e.what());
  }
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  if (gStop) {
    Log::warn("interrupted: the last complete epoch's checkpoint is in " + o.out +
              " (run the same command again to resume)");
    throw Error("training interrupted");
  }
  Log::info("wrote " + (fs::path(o.out) / "model.pt").string() + ", losses.csv and losses.png");
}

}  // namespace

void addTrainVerb(CLI::App& root) {
  auto o = std::make_shared<TrainOptions>();
  CLI::App* verb = root.add_subcommand(
      "train", "Train GSNet (LibTorch, CPU) on a dataset's training scenes; resumable");
  verb->add_option("DATASET_ROOT", o->dataset, "Dataset root in the GraspNet layout")->required();
  verb->add_option("--camera", o->camera, "kinect or realsense")->capture_default_str();
  verb->add_option("--out", o->out,
                   "Model folder: model.pt, last.pt and epoch_NN.pt checkpoints, losses.csv/png")
      ->required();
  verb->add_option("--scenes", o->scenes, "Scenes A:B (default: the dataset's train split)");
  verb->add_option("--epochs", o->epochs, "Epochs (GSNet: 10)")->capture_default_str();
  verb->add_option("--batch", o->batch, "Samples per step (GSNet: 4)")->capture_default_str();
  verb->add_option("--repeat", o->repeat,
                   "Visit every frame this many times per epoch, each with its own point draw "
                   "(e.g. --scenes 0:0 --repeat 300 overfits one scene to check the pipeline)")
      ->capture_default_str();
  verb->add_option("--points", o->points, "Points per sample (GSNet: 15000)")
      ->capture_default_str();
  verb->add_option("--width", o->width, "small (widths / 4) or paper (C = 512)")
      ->capture_default_str();
  verb->add_option("--lr", o->learningRate, "Adam learning rate (x 0.95 per epoch)")
      ->capture_default_str();
  verb->add_option("--seed", o->seed, "Seed of shuffling, sampling and augmentation")
      ->capture_default_str();
  verb->add_flag("--no-resume", o->noResume, "Start over even when OUT/last.pt exists");
  verb->add_flag("--no-augment", o->noAugment, "No mirror / rotation augmentation");
  verb->add_flag("--evaluate", o->evaluate,
                 "Do not train: losses and point/view ranking errors of OUT/model.pt on the test "
                 "split (or --scenes)");
  verb->callback([o] { runTrain(*o); });
}

}  // namespace graspscope::app
