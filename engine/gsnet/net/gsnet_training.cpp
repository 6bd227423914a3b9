// graspscope: engine/gsnet/net/gsnet_training.cpp — GSNet's training loop, evaluation, checkpoints.
#include "engine/gsnet/net/gsnet_training.h"

#include <torch/torch.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <random>

#include "engine/core/error.h"
#include "engine/gsnet/input_pipeline.h"
#include "engine/gsnet/net/gsnet_checkpoint.h"
#include "engine/gsnet/net/gsnet_inference.h"
#include "engine/gsnet/net/torch_pickle.h"
#include "engine/gsnet/net/training_checkpoint.h"
#include "engine/gsnet/rank_error.h"
#include "engine/gsnet/seed_selection.h"
#include "engine/gsnet/training_labels.h"

namespace graspscope::gsnet {
namespace fs = std::filesystem;
namespace {

// splitmix64: decorrelates (seed, epoch) pairs that differ in one bit.
std::uint64_t mixSeed(std::uint64_t seed, std::uint64_t epoch) {
  std::uint64_t z = seed * 0x9E3779B97F4A7C15ull + epoch + 0x632BE59BD9B4E019ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// Fisher–Yates on mt19937_64 with a plain modulo draw: std::shuffle's distribution is
// implementation-defined and the order must not change with the standard library.
std::vector<std::size_t> shuffledOrder(std::size_t n, std::uint64_t seed) {
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i)
    order[i] = i;
  std::mt19937_64 rng(seed);
  for (std::size_t i = n; i > 1; --i)
    std::swap(order[i - 1], order[rng() % i]);
  return order;
}

// FPS over the object points (or all points): seeds for a sample the network sees no graspable
// point in, so its labels and losses still exist.
std::vector<int> fallbackSeeds(const TrainingSample& s) {
  std::vector<int> candidates;
  for (std::size_t i = 0; i < s.objectness.size(); ++i)
    if (s.objectness[i] != 0) candidates.push_back(static_cast<int>(i));
  if (candidates.empty())
    for (std::size_t i = 0; i < s.points.size(); ++i)
      candidates.push_back(static_cast<int>(i));
  const std::vector<Eigen::Vector3f> pts = gatherPoints(s.points, candidates);
  std::vector<int> seeds = furthestPointSample(pts, kNumSeeds);
  for (int& i : seeds)
    i = candidates[static_cast<std::size_t>(i)];
  return seeds;
}

std::vector<ObjectGraspLabels> objectLabels(const TrainingSample& s) {
  std::vector<ObjectGraspLabels> out;
  for (const TrainingObject& o : s.objects)
    out.push_back({o.pose, o.points, o.scores, o.widths});
  return out;
}

torch::Tensor floatTensor(const std::vector<float>& v, std::vector<std::int64_t> shape) {
  return torch::from_blob(const_cast<float*>(v.data()), shape, torch::kFloat).clone();
}

void addReport(LossReport& sum, const LossReport& r, double w) {
  sum.total += w * r.total;
  sum.objectness += w * r.objectness;
  sum.graspness += w * r.graspness;
  sum.view += w * r.view;
  sum.score += w * r.score;
  sum.width += w * r.width;
  sum.rankError += w * r.rankError;
  sum.objectnessAccuracy += w * r.objectnessAccuracy;
}

}  // namespace

LossReport toLossReport(const GsnetLosses& l) {
  LossReport r;
  r.total = l.total.item<double>();
  r.objectness = l.objectness.item<double>();
  r.graspness = l.graspness.item<double>();
  r.view = l.view.item<double>();
  r.score = l.score.item<double>();
  r.width = l.width.item<double>();
  r.rankError = l.rankError.item<double>();
  r.objectnessAccuracy = l.objectnessAcc.item<double>();
  return r;
}

GsnetConfig configForWidth(const std::string& width) {
  if (width == "paper") return GsnetConfig::paper();
  if (width == "small") return GsnetConfig::small();
  throw std::invalid_argument("gsnet: unknown network width '" + width +
                              "' (expected paper or small)");
}

BatchLoss gsnetBatchLoss(GsnetNet& net, const std::vector<TrainingSample>& batch) {
  const auto b = static_cast<std::int64_t>(batch.size());
  std::vector<std::span<const Eigen::Vector3f>> clouds;
  for (const TrainingSample& s : batch) {
    if (s.graspness.size() != s.points.size() || s.objectness.size() != s.points.size())
      throw Error("GSNet training: a sample has " + std::to_string(s.points.size()) +
                  " points but " + std::to_string(s.graspness.size()) + " graspness and " +
                  std::to_string(s.objectness.size()) + " objectness labels");
    clouds.emplace_back(s.points);
  }
  const torch::Tensor points = pointsTensor(clouds);
  const std::int64_t n = points.size(1), m = kNumSeeds;
  const QuantizedCloud q = sparseQuantize(points, kVoxelSize);
  const PointFeatures pf =
      net->encode(makeSparseTensor(q.coords, q.feats), q.quantize2original, b, n);

  // Seeds from the predicted heads, as GSNet's forward (detached: selection is not trained).
  BatchLoss out;
  const std::vector<float> logits = toFloatVector(pf.objectness),
                           gness = toFloatVector(pf.graspness);
  std::vector<std::vector<int>> seedIdx(batch.size());
  std::vector<std::vector<Eigen::Vector3f>> seedXyz(batch.size());
  for (std::int64_t i = 0; i < b; ++i) {
    const float* l = logits.data() + 2 * i * n;
    seedIdx[i] = chooseSeeds(batch[i].points, {l, size_t(n)}, {l + n, size_t(n)},
                             {gness.data() + i * n, size_t(n)}, false)
                     .indices;
    if (seedIdx[i].empty()) {
      seedIdx[i] = fallbackSeeds(batch[i]);
      ++out.fallbackSeeds;
    }
    seedXyz[i] = gatherPoints(batch[i].points, seedIdx[i]);
  }
  auto [xyz, feat] = gatherSeeds(points, pf.features, indexTensor(seedIdx, {b, m}));
  const ApproachOutput view = net->approach(feat);
  const torch::Tensor topViews = view.topViewInds.to(torch::kInt).contiguous();

  // §6.7: nearest label point per seed, its view graspness, labels at the chosen view.
  std::vector<float> viewLabel, scores, widths;
  std::vector<std::vector<Eigen::Matrix3f>> rotations(batch.size());
  std::vector<MatchedGraspLabels> matched(batch.size());
  for (std::int64_t i = 0; i < b; ++i) {
    const std::vector<ObjectGraspLabels> objects = objectLabels(batch[i]);
    try {
      const SeedGraspLabels labels = assignSeedLabels(objects, seedXyz[i]);
      const int* tv = topViews.data_ptr<int>() + i * m;
      matched[i] = matchTopViews(labels, objects, std::span<const int>(tv, size_t(m)));
      viewLabel.insert(viewLabel.end(), labels.viewGraspness.begin(), labels.viewGraspness.end());
    } catch (const Error& e) {
      throw Error("GSNet training: batch sample " + std::to_string(i) + ": " + e.what());
    }
    rotations[i] = std::move(matched[i].viewRotations);
  }
  std::vector<std::span<float>> targetSpans;
  for (MatchedGraspLabels& ml : matched)
    targetSpans.emplace_back(ml.scores);
  toScoreTargets(targetSpans);
  for (const MatchedGraspLabels& ml : matched) {
    scores.insert(scores.end(), ml.scores.begin(), ml.scores.end());
    widths.insert(widths.end(), ml.widths.begin(), ml.widths.end());
  }

  const SwadOutput swad = net->grasp(xyz, view.seedFeatures, groupSeeds(seedXyz, rotations),
                                     rotationsTensor(rotations));
  std::vector<std::int64_t> objLabel;
  std::vector<float> gLabel;
  for (const TrainingSample& s : batch) {
    objLabel.insert(objLabel.end(), s.objectness.begin(), s.objectness.end());
    gLabel.insert(gLabel.end(), s.graspness.begin(), s.graspness.end());
  }
  const auto v = view.viewScore.size(2), a = swad.score.size(2), d = swad.score.size(3);
  GsnetLossInputs in;
  in.objectnessScore = pf.objectness;
  in.objectnessLabel = torch::tensor(objLabel, torch::kLong).reshape({b, n});
  in.graspnessScore = pf.graspness;
  in.graspnessLabel = floatTensor(gLabel, {b, n});
  in.viewScore = view.viewScore;
  in.viewLabel = floatTensor(viewLabel, {b, m, v});
  in.scorePred = swad.score;
  in.scoreLabel = floatTensor(scores, {b, m, a, d});
  in.widthPred = swad.width;
  in.widthLabel = floatTensor(widths, {b, m, a, d});
  out.losses = computeGsnetLoss(in);
  out.viewScore = view.viewScore;
  out.viewLabel = in.viewLabel;
  return out;
}

void trainGsnet(const TrainRequest& request, const SampleSource& samples,
                const TrainCallbacks& callbacks) {
  if (request.outDir.empty()) throw std::invalid_argument("gsnet: training needs an outDir");
  if (request.samples == 0 || request.batch < 1 || !samples)
    throw std::invalid_argument("gsnet: training needs samples and a batch size ≥ 1");
  const GsnetConfig config = configForWidth(request.width);
  const fs::path dir(request.outDir);
  fs::create_directories(dir);
  const fs::path last = dir / "last.pt";
  const bool resuming = request.resume && fs::exists(last);
  if (resuming) {  // before building the network: a paper-width one takes a while
    const std::string mismatch = readGsnetConfig(last.string()).describeMismatch(config);
    if (!mismatch.empty())
      throw GsnetFileError("gsnet: " + last.string() + ": cannot resume with --width " +
                           request.width +
                           ", the checkpoint's widths differ (file vs requested): " + mismatch);
  }
  if (!resuming && !request.initWeights.empty()) {
    const std::string mismatch = readGsnetConfig(request.initWeights).describeMismatch(config);
    if (!mismatch.empty())
      throw GsnetFileError("gsnet: " + request.initWeights + ": cannot start --width " +
                           request.width +
                           " from it, its widths differ (file vs requested): " + mismatch);
  }
  torch::manual_seed(request.seed);
  GsnetNet net(config);
  if (!resuming && !request.initWeights.empty()) loadGsnetWeights(net, request.initWeights);
  torch::optim::Adam opt(net->parameters(), torch::optim::AdamOptions(request.learningRate));
  const std::size_t batchSize = static_cast<std::size_t>(request.batch);
  const std::size_t steps = (request.samples + batchSize - 1) / batchSize;
  TrainingPosition at;
  if (resuming) {
    at = resumeTraining(net, opt, last);
    // A step index only means the same samples with the same epoch size.
    if (at.stepInEpoch > 0 && at.stepsPerEpoch != steps)
      throw GsnetFileError(
          "gsnet: " + last.string() + ": stopped at step " + std::to_string(at.stepInEpoch) +
          " of " + std::to_string(at.stepsPerEpoch) + " in epoch " +
          std::to_string(at.epochsDone + 1) + ", but this run has " + std::to_string(steps) +
          " steps per epoch (other scenes, --batch or --repeat): resume with the settings it "
          "was started with");
  }
  at.stepsPerEpoch = steps;
  CheckpointWriter checkpoints(net, opt, dir);
  std::size_t sinceCheckpoint = 0;

  for (; at.epochsDone < request.epochs; ++at.epochsDone, at.stepInEpoch = 0, at.epochSum = {}) {
    const int epoch = at.epochsDone;
    for (auto& group : opt.param_groups())
      static_cast<torch::optim::AdamOptions&>(group.options())
          .lr(request.learningRate * std::pow(0.95, epoch));
    const std::uint64_t epochSeed = mixSeed(request.seed, static_cast<std::uint64_t>(epoch));
    const std::vector<std::size_t> order = shuffledOrder(request.samples, epochSeed);
    net->train();
    for (; at.stepInEpoch < steps; ++at.stepInEpoch) {
      const std::size_t step = at.stepInEpoch;
      if (callbacks.stopRequested && callbacks.stopRequested()) {
        if (sinceCheckpoint > 0) {  // keep every finished step
          checkpoints.writeMidEpoch(at);
          if (callbacks.onCheckpoint) callbacks.onCheckpoint(epoch, step);
        }
        return;
      }
      // torch's RNG (the multinomial view draws) per step, so a run resumed at any step repeats
      // the uninterrupted one.
      torch::manual_seed(mixSeed(epochSeed, step + 1));
      std::vector<TrainingSample> batch;
      for (std::size_t i = step * batchSize; i < std::min(request.samples, (step + 1) * batchSize);
           ++i)
        batch.push_back(samples(order[i], epochSeed));
      BatchLoss loss = gsnetBatchLoss(net, batch);
      batch.clear();  // label arrays can be large; free them before backward
      opt.zero_grad();
      loss.losses.total.backward();
      opt.step();
      const LossReport report = toLossReport(loss.losses);
      addReport(at.epochSum, report, 1.0 / static_cast<double>(steps));
      if (callbacks.onStep) callbacks.onStep(epoch, step, steps, report);
      ++sinceCheckpoint;
      if (request.checkpointEvery > 0 && sinceCheckpoint >= request.checkpointEvery &&
          step + 1 < steps) {
        TrainingPosition next = at;
        next.stepInEpoch = step + 1;
        checkpoints.writeMidEpoch(next);
        sinceCheckpoint = 0;
        if (callbacks.onCheckpoint) callbacks.onCheckpoint(epoch, step + 1);
      }
    }
    TrainingPosition done = at;
    done.epochsDone = epoch + 1;
    done.stepInEpoch = 0;
    done.epochSum = {};
    checkpoints.writeEpoch(done);
    sinceCheckpoint = 0;
    if (callbacks.onEpoch) callbacks.onEpoch(epoch, at.epochSum);
  }
}

void evaluateGsnet(GsnetNet& net, const SampleSource& samples, std::size_t count, LossReport& mean,
                   double& viewRankErr) {
  mean = LossReport{};
  viewRankErr = 0.0;
  if (count == 0) return;
  net->eval();
  torch::NoGradGuard noGrad;
  for (std::size_t i = 0; i < count; ++i) {
    const BatchLoss loss = gsnetBatchLoss(net, {samples(i, 0)});
    addReport(mean, toLossReport(loss.losses), 1.0 / static_cast<double>(count));
    viewRankErr += viewRankError(toFloatVector(loss.viewScore), toFloatVector(loss.viewLabel),
                                 static_cast<int>(loss.viewScore.size(2))) /
                   static_cast<double>(count);
  }
}

ModelInfo describeModel(const GsnetConfig& config, int epochs) {
  ModelInfo info;
  info.width = config == GsnetConfig::paper()   ? "paper"
               : config == GsnetConfig::small() ? "small"
                                                : "custom";
  info.seedDim = config.seedDim();
  info.cropDim = config.cropDim;
  info.epochs = epochs;
  return info;
}

ModelInfo describeGsnetFile(const std::string& path) {
  bool torchSave = false;
  try {
    torchSave = weightFileKind(path) == WeightFileKind::TorchSave;
  } catch (const TorchSaveError&) {
    // readGsnetConfig below names the problem
  }
  if (torchSave) {
    const ReferenceCheckpoint ckpt = readReferenceCheckpoint(path, /*shapesOnly=*/true);
    return describeModel(referenceConfig(ckpt.state, path), ckpt.epoch);
  }
  const GsnetConfig config = readGsnetConfig(path);  // throws naming the file
  const int epochs = readGsnetEpochs(path);
  return describeModel(config, epochs);
}

}  // namespace graspscope::gsnet
