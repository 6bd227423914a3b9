// graspscope: app/cli/train_verb.cpp — `graspscope train`: GSNet on a dataset's training scenes,
// with a progress bar, loss curves (CSV + PNG) and checkpoints to resume from (every epoch, every
// --checkpoint-every steps and on Ctrl-C).
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "app/cli/cli_support.h"
#include "app/cli/verbs.h"
#include "app/session/gsnet_plugin.h"
#include "engine/core/error.h"
#include "engine/core/log.h"
#include "engine/core/parallel.h"
#include "engine/core/progress.h"
#include "io/dataset/eval_results.h"
#include "io/dataset/gsnet_training_data.h"
#include "io/formats/atomic_file.h"
#include "io/formats/train_curves.h"

namespace graspscope::app {
using io::CurveTable;
namespace {
namespace fs = std::filesystem;

std::atomic<bool> gStop{false};
extern "C" void onInterrupt(int) {
  gStop = true;
}

struct TrainOptions {
  std::string dataset, camera = "kinect", out, scenes, width = "small";
  int epochs = 10, batch = 4, repeat = 1;
  std::size_t points = 15000, cacheMb = 4096;
  double learningRate = 1e-3;
  std::string validateScenes, init;
  int validateEvery = 0;
  std::size_t checkpointEvery = 100, stopAfterSteps = 0;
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
  // Training on every scene would silently train on the test split too.
  if (!o.evaluate)
    throw Error(o.dataset,
                "has no scene in its train split (splits.json, or GraspNet's scenes "
                "0-99 without one): pass --scenes A:B to choose the scenes to train on");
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
    gsnetPlugin().evaluate(model, source, data.size(), mean, viewRank, threadLimit());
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
      mean.view, mean.score, mean.width, 100.0 * mean.objectnessAccuracy, mean.rankError, viewRank);
}

std::vector<double> lossValues(const gsnet::LossReport& l) {
  return {l.total, l.objectness, l.graspness, l.view,
          l.score, l.width,      l.rankError, l.objectnessAccuracy};
}

CurveTable lossTable() {
  CurveTable t;
  t.columns = {"epoch", "step",  "total", "objectness", "graspness",
               "view",  "score", "width", "rank",       "objectness_acc"};
  return t;
}

/// validation.csv: the held-out scenes after every --validate-every epochs, so a run shows
/// when it stops improving (the training losses alone cannot).
CurveTable validationTable() {
  CurveTable t;
  t.columns = {"epoch", "step",  "loss",           "objectness", "graspness", "view",
               "score", "width", "objectness_acc", "point_rank", "view_rank"};
  return t;
}

/// Held-out losses of the checkpoint just written, as one validation.csv row.
std::vector<double> validate(const TrainOptions& o, io::GsnetTrainingData& data, int epoch,
                             double step) {
  const gsnet::SampleSource source = [&data](std::size_t i, std::uint64_t seed) {
    return toTrainingSample(data.sample(i, seed, false));
  };
  gsnet::LossReport m;
  double viewRank = 0;
  gsnetPlugin().evaluate((fs::path(o.out) / "model.pt").string(), source, data.size(), m, viewRank,
                         threadLimit());
  return {double(epoch),        step,        m.total, m.objectness,
          m.graspness,          m.view,      m.score, m.width,
          m.objectnessAccuracy, m.rankError, viewRank};
}

void runTrain(const TrainOptions& o) {
  if (!io::GraspNetLayout::looksLikeDataset(o.dataset))
    throw Error(o.dataset, "is not a dataset root in the GraspNet layout (scenes/, models/)");
  if (o.width != "small" && o.width != "paper") throw Error("--width must be small or paper");
  if (o.epochs < 1 || o.batch < 1 || o.repeat < 1 || o.points < 1024)
    throw Error("--epochs, --batch and --repeat must be positive and --points at least 1024");
  if (o.validateEvery < 0) throw Error("--validate-every must be 0 (off) or a number of epochs");
  const io::GraspNetLayout layout(o.dataset);
  const std::vector<int> scenes = trainingScenes(o, layout);
  io::GsnetTrainingOptions to;
  to.numPoints = o.points;
  to.cacheBytes = o.cacheMb << 20;
  auto data = std::make_shared<io::GsnetTrainingData>(o.dataset, o.camera, scenes, to);
  if (o.evaluate) return runEvaluate(o, *data, scenes);
  const bool augment = !o.noAugment;
  // --repeat K: every frame K times per epoch, each time with its own draw (the index picks
  // the frame, the seed mixes in which repetition it is).
  const std::size_t frames = data->size();
  const gsnet::SampleSource source = [data, augment, frames](std::size_t i, std::uint64_t seed) {
    return toTrainingSample(
        data->sample(i % frames, seed + 0x9E3779B97F4A7C15ull * (i / frames), augment));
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
  q.checkpointEvery = o.checkpointEvery;
  if (!o.init.empty()) q.initWeights = resolveModelPath(o.init);
  CurveTable losses = lossTable(), validation = validationTable();
  if (q.resume) {
    losses.read(fs::path(o.out) / "losses.csv");
    validation.read(fs::path(o.out) / "validation.csv");
  }
  std::unique_ptr<io::GsnetTrainingData> held;
  if (o.validateEvery > 0) {
    std::vector<int> heldScenes;
    if (!o.validateScenes.empty()) {
      heldScenes = parseSelection(o.validateScenes, layout.scenes(), "--validate-scenes");
    } else {
      for (const auto& s : io::datasetSplits(o.dataset, layout.scenes()))
        if (s.name == "test") heldScenes = s.scenes;
      if (heldScenes.empty())
        throw Error(o.dataset,
                    "has no \"test\" split for --validate-every; name held-out "
                    "scenes with --validate-scenes A:B");
    }
    held = std::make_unique<io::GsnetTrainingData>(o.dataset, o.camera, heldScenes, to);
  }
  bool firstStep = true;
  std::string stoppedAt;  // the last mid-epoch checkpoint
  bool finished = false;  // the last epoch's checkpoint is written
  std::size_t stepsThisRun = 0;
  const std::size_t stepsPerEpoch = (q.samples + q.batch - 1) / q.batch;
  std::unique_ptr<Progress> progress;
  gsnet::TrainCallbacks cb;
  cb.onStep = [&](int epoch, std::size_t step, std::size_t steps, const gsnet::LossReport& l) {
    if (firstStep) {  // steps being redone after an interruption replace their old rows
      losses.dropFrom(epoch, double(step));
      validation.dropFromEpoch(epoch);
      firstStep = false;
      if (step > 0)
        Log::info("resuming epoch " + std::to_string(epoch + 1) + " at step " +
                  std::to_string(step + 1) + " of " + std::to_string(steps));
    }
    if (!progress) {
      progress = std::make_unique<Progress>("epoch " + std::to_string(epoch + 1), steps);
      progress->advance(step);  // a resumed epoch starts where it stopped
    }
    progress->advance();
    ++stepsThisRun;
    std::vector<double> r = {double(epoch), double(step)};
    for (double v : lossValues(l))
      r.push_back(v);
    losses.rows.push_back(r);
  };
  cb.onEpoch = [&](int epoch, const gsnet::LossReport& m) {
    finished = epoch + 1 >= o.epochs;
    stoppedAt.clear();
    if (progress) progress->finish();
    progress.reset();
    losses.write(o.out, "losses");
    std::string heldOut;
    if (held && (epoch + 1) % o.validateEvery == 0) {
      validation.rows.push_back(validate(o, *held, epoch, double((epoch + 1) * stepsPerEpoch)));
      validation.write(o.out, "validation");
      const auto& v = validation.rows.back();
      char line[160];
      std::snprintf(line, sizeof line,
                    "; held-out loss %.4f, objectness %.2f %%, rank error point %.4f view %.4f",
                    v[2], 100 * v[8], v[9], v[10]);
      heldOut = line;
    }
    Log::info("epoch " + std::to_string(epoch + 1) + ": loss " + std::to_string(m.total) +
              " (view " + std::to_string(m.view) + ", score " + std::to_string(m.score) +
              ", rank error " + std::to_string(m.rankError) + ")" + heldOut + "; checkpoint in " +
              o.out);
  };
  cb.onCheckpoint = [&](int epoch, std::size_t nextStep) {
    losses.write(o.out, "losses");
    stoppedAt = "epoch " + std::to_string(epoch + 1) + " step " + std::to_string(nextStep);
  };
  cb.stopRequested = [&] {
    return gStop.load() || (o.stopAfterSteps > 0 && stepsThisRun >= o.stopAfterSteps);
  };
  std::signal(SIGINT, onInterrupt);
  std::signal(SIGTERM, onInterrupt);
  Log::info("training on " + std::to_string(q.samples) + " frames of " +
            std::to_string(scenes.size()) + " scene(s), " + std::to_string(stepsPerEpoch) +
            " steps per epoch, width " + o.width);
  try {
    q.threads = threadLimit();
    gsnetPlugin().train(q, source, cb);
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw Error(e.what());
  }
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  if (gStop) {
    if (progress) progress->finish();
    Log::warn("interrupted: " +
              (stoppedAt.empty() ? std::string("the last complete epoch's") : "the " + stoppedAt) +
              " checkpoint is in " + o.out + " (run the same command again to resume there)");
    throw Error("training interrupted");
  }
  if (!finished && stepsThisRun > 0) {  // --stop-after-steps
    if (progress) progress->finish();
    Log::info("stopped after " + std::to_string(stepsThisRun) + " steps (--stop-after-steps) at " +
              (stoppedAt.empty() ? std::string("an epoch's end") : stoppedAt) + "; checkpoint in " +
              o.out + " (run again to continue)");
    return;
  }
  Log::info("wrote " + (fs::path(o.out) / "model.pt").string() + ", losses.csv and losses.png");
}

}  // namespace

void addTrainVerb(CLI::App& root) {
  auto o = std::make_shared<TrainOptions>();
  CLI::App* verb = root.add_subcommand(
      "train", "Train GSNet (LibTorch, CPU) on a dataset's training scenes; resumable");
  verb->add_option("DATASET_ROOT", o->dataset, "Dataset root in the GraspNet layout")->required();
  verb->add_option("--camera", o->camera, "kinect or realsense")
      ->capture_default_str()
      ->check(cameraName());
  verb->add_option("--out", o->out,
                   "Model folder: model.pt, last.pt and epoch_NN.pt checkpoints, losses.csv/png")
      ->required();
  verb->add_option("--scenes", o->scenes, "Scenes A:B (default: the dataset's train split)");
  verb->add_option("--epochs", o->epochs, "Epochs (GSNet: 10)")
      ->capture_default_str()
      ->check(positiveInteger());
  verb->add_option("--batch", o->batch, "Samples per step (GSNet: 4)")
      ->capture_default_str()
      ->check(positiveInteger());
  verb->add_option("--repeat", o->repeat,
                   "Visit every frame this many times per epoch, each with its own point draw "
                   "(e.g. --scenes 0 --repeat 250 --batch 1 --no-augment overfits scene 0 to "
                   "check the pipeline)")
      ->capture_default_str()
      ->check(positiveInteger());
  verb->add_option("--points", o->points, "Points per sample (GSNet: 15000)")
      ->capture_default_str()
      ->check(positiveInteger());
  verb->add_option("--cache-mb", o->cacheMb,
                   "Memory for scene labels and prepared frames (a synthetic scene needs ~100 "
                   "MB, a GraspNet scene gigabytes); beyond it scenes are read again")
      ->capture_default_str()
      ->check(nonNegativeInteger());
  verb->add_option("--width", o->width, "small (widths / 4) or paper (C = 512)")
      ->capture_default_str();
  verb->add_option("--lr", o->learningRate, "Adam learning rate (x 0.95 per epoch)")
      ->capture_default_str()
      ->check(positiveNumber());
  verb->add_option("--seed", o->seed, "Seed of shuffling, sampling and augmentation")
      ->capture_default_str()
      ->check(nonNegativeInteger());
  verb->add_option("--validate-every", o->validateEvery,
                   "Every K epochs (0: never), the held-out losses and ranking errors of that "
                   "epoch's checkpoint on the test split (or --validate-scenes), into "
                   "OUT/validation.csv/png")
      ->check(nonNegativeInteger());
  verb->add_option("--validate-scenes", o->validateScenes,
                   "Held-out scenes A:B for --validate-every (default: the test split)");
  verb->add_option("--checkpoint-every", o->checkpointEvery,
                   "Also save OUT/last.pt and model.pt every N steps inside an epoch, so a killed "
                   "run loses at most N steps (0: at epoch ends only; Ctrl-C always saves)")
      ->capture_default_str()
      ->check(nonNegativeInteger());
  verb->add_option("--stop-after-steps", o->stopAfterSteps,
                   "Save and stop after N steps of this run (a time-limited cluster job: the next "
                   "job with the same command continues); 0: run to the last epoch")
      ->capture_default_str()
      ->check(nonNegativeInteger());
  verb->add_option("--init", o->init,
                   "Start from this model's weights (same --width; a fresh optimiser) instead of "
                   "random ones; ignored when resuming from OUT/last.pt");
  verb->add_flag("--no-resume", o->noResume, "Start over even when OUT/last.pt exists");
  verb->add_flag("--no-augment", o->noAugment, "No mirror / rotation augmentation");
  verb->add_flag("--evaluate", o->evaluate,
                 "Do not train: losses and point/view ranking errors of OUT/model.pt on the test "
                 "split (or --scenes)");
  verb->callback([o] { runTrain(*o); });
}

}  // namespace graspscope::app
