// graspscope: engine/gsnet/gsnet_api.h — GSNet as the rest of graspscope sees it: plain types
// in, plain types out. The network (LibTorch) lives in the plugin libgraspscope_gsnet_net.so,
// loaded with dlopen only by the verbs that need it, because linking torch costs every process
// ~0.8 s of dynamic linking (render and the tests would pay it for nothing).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "engine/grasp/grasp.h"
#include "engine/gsnet/end_points.h"

namespace graspscope::gsnet {

struct InferenceOptions {
  std::size_t points = 15000;  ///< sampled from the cloud as GSNet's loader does (§6.2)
  std::uint32_t seed = 0;      ///< of that sampling
  bool uniformSeeds = false;   ///< ablation (paper Tab. 4): FPS over all points, not graspable
  /// The cloud already is the network's input (e.g. a reference's sampled points): feed every
  /// point in its order, no sampling (`points` and `seed` are ignored).
  bool asSampled = false;
  /// LibTorch's threads for this call (0: GRASPSCOPE_TORCH_THREADS, else 2). The caller's own
  /// thread counts (torch's, OpenBLAS's) are put back afterwards; in a child forked after the
  /// plugin ran, one thread is used (GNU OpenMP's pool does not survive fork()).
  unsigned threads = 0;
};

/// One object of a training sample, in the form training_labels.h consumes.
struct TrainingObject {
  Eigen::Matrix<float, 3, 4> pose;      ///< object → (augmented) camera
  std::vector<Eigen::Vector3f> points;  ///< label points, object frame
  std::vector<float> scores;            ///< points × 14400 μ, collision → 0
  std::vector<float> widths;            ///< points × 14400 metres
};

/// One training sample (reference §6.2): sampled, augmented points with their labels.
struct TrainingSample {
  std::vector<Eigen::Vector3f> points;
  std::vector<float> graspness;          ///< per point
  std::vector<std::uint8_t> objectness;  ///< per point, 1 = object
  std::vector<TrainingObject> objects;   ///< objects with ≥ 50 sampled points
};

/// Draws sample `index` (0 ≤ index < count) for an epoch; `seed` varies per epoch.
using SampleSource = std::function<TrainingSample(std::size_t index, std::uint64_t seed)>;

/// Loss terms of one step or the mean over an epoch (reference §6.8).
struct LossReport {
  double total = 0, objectness = 0, graspness = 0, view = 0, score = 0, width = 0;
  double rankError = 0;           ///< point graspness ranking error on object points
  double objectnessAccuracy = 0;  ///< fraction of points whose argmax objectness is the label
};

struct TrainRequest {
  std::string outDir;       ///< checkpoints: epoch_NN.pt, last.pt, model.pt
  std::size_t samples = 0;  ///< training set size for SampleSource
  int epochs = 10, batch = 4;
  double learningRate = 1e-3;   ///< × 0.95^epoch, set at each epoch start
  std::string width = "paper";  ///< "paper" (C = 512) or "small" (widths / 4)
  bool resume = true;           ///< continue from outDir/last.pt when it is there
  std::uint64_t seed = 1;
  /// Also write last.pt and model.pt after every this many optimiser steps inside an epoch, so
  /// a killed run loses at most that many (0: at epoch ends and on a stop request only).
  std::size_t checkpointEvery = 0;
  /// When not resuming: start from this weight file's weights (either format, same widths)
  /// with a fresh optimiser, instead of a random initialisation. Empty: random.
  std::string initWeights;
  unsigned threads = 0;  ///< LibTorch's threads (0: as InferenceOptions::threads says)
};

struct TrainCallbacks {
  std::function<void(int epoch, std::size_t step, std::size_t steps, const LossReport&)> onStep;
  std::function<void(int epoch, const LossReport& mean)> onEpoch;  ///< after its checkpoint
  std::function<bool()> stopRequested;  ///< checked between steps (Ctrl-C)
  /// After a mid-epoch last.pt: the run would resume at step `nextStep` of `epoch`.
  std::function<void(int epoch, std::size_t nextStep)> onCheckpoint;
};

/// The model of a weight file: widths and how it was trained.
struct ModelInfo {
  std::string width;  ///< "paper", "small" or "custom"
  /// "graspscope" (train's own weight files) or "graspness_implementation" (a torch.save
  /// checkpoint of the published code).
  std::string format = "graspscope";
  int seedDim = 0, cropDim = 0;
  int epochs = 0;  ///< epochs trained (0 when unknown)
};

/// The plugin's entry points. Errors are thrown as std::runtime_error whose what() names the
/// file and the problem (graspscope::Error's type does not cross the dlopen boundary).
struct GsnetPluginApi {
  int abiVersion = 6;  // 6: GsnetOutput is EndPoints + ForwardStats
  void (*predict)(const std::string& modelPath, const std::vector<Eigen::Vector3f>& cloud,
                  const InferenceOptions& options, GsnetOutput& out);
  void (*train)(const TrainRequest& request, const SampleSource& samples,
                const TrainCallbacks& callbacks);
  /// Losses of a model on samples without training (held-out evaluation), plus the paper's
  /// view ranking error in viewRankError.
  void (*evaluate)(const std::string& modelPath, const SampleSource& samples, std::size_t count,
                   LossReport& mean, double& viewRankError, unsigned threads);
  ModelInfo (*describe)(const std::string& modelPath);
};

/// Symbol the plugin exports: extern "C" const GsnetPluginApi* graspscopeGsnetPlugin();
inline constexpr const char* kGsnetPluginSymbol = "graspscopeGsnetPlugin";
inline constexpr const char* kGsnetPluginLibrary = "libgraspscope_gsnet_net.so";

}  // namespace graspscope::gsnet
