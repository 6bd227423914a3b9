// graspscope: engine/gsnet/net/gsnet_training.h — GSNet's training loop, held-out evaluation and
// checkpoints (reference §6.2 step 5, §6.7–§6.10).
#pragma once

#include <string>
#include <vector>

#include "engine/gsnet/gsnet_api.h"
#include "engine/gsnet/net/gsnet_loss.h"
#include "engine/gsnet/net/gsnet_model.h"

namespace graspscope::gsnet {

/// One batch through the whole network with its labels.
struct BatchLoss {
  GsnetLosses losses;
  torch::Tensor viewScore;  ///< (B,M,V) predicted view scores
  torch::Tensor viewLabel;  ///< (B,M,V) view graspness labels of the seeds
  /// Samples whose predicted graspable set was empty, so their seeds came from FPS over the
  /// object points (the fallback below).
  int fallbackSeeds = 0;
};

/// GSNet's forward + labels + loss on `batch` (every sample with the same point count). Runs in
/// the module's current mode: training → multinomial views (ApproachNet), eval → argmax.
/// Seeds come from the PREDICTED objectness and graspness like GSNet's forward. Deviation: a
/// sample with no predicted graspable point (the reference crashes, which happens at random
/// init) takes FPS over its object points (objectness label 1), or over all points when it has
/// none, so early training goes on. CloudCrop groups and rotates with each seed's matched label
/// view rotation (§6.7 step 6), not the template rotation. Throws graspscope::Error when a
/// sample has no label point or its arrays are inconsistent.
BatchLoss gsnetBatchLoss(GsnetNet& net, const std::vector<TrainingSample>& batch);

/// The network widths of TrainRequest::width: "paper" or "small"; throws std::invalid_argument.
GsnetConfig configForWidth(const std::string& width);

/// GSNet's schedule (§6.9): Adam, lr = learningRate·0.95^epoch set at each epoch start, every
/// epoch a shuffled pass over request.samples in batches of request.batch (the last one may be
/// smaller). Epochs are 0-based in the callbacks; after epoch e it writes
/// outDir/epoch_{e+1:02}.pt, last.pt and model.pt (training_checkpoint.h) and calls onEpoch.
/// Every request.checkpointEvery steps inside an epoch, and when stopRequested (checked before
/// every step) stops a run with steps not yet saved, it writes last.pt and model.pt with the
/// position in the epoch and calls onCheckpoint. The shuffle and the sample seed (passed to
/// `samples`) are reseeded from (request.seed, epoch) and torch's RNG (view sampling) from
/// (request.seed, epoch, step), so a run resumed at any checkpoint repeats the uninterrupted
/// one. resume with outDir/last.pt present continues where it stopped; its widths must match
/// request.width, and a mid-epoch checkpoint the number of steps per epoch.
void trainGsnet(const TrainRequest& request, const SampleSource& samples,
                const TrainCallbacks& callbacks);

/// Mean losses of `net` over samples 0..count−1 (sample seed 0), one sample per batch, eval
/// mode, no autograd, seeds and labels as in training but views by argmax; viewRankError is
/// the mean over samples of rank_error.h's viewRankError(view scores, view graspness).
void evaluateGsnet(GsnetNet& net, const SampleSource& samples, std::size_t count, LossReport& mean,
                   double& viewRankError);

/// The widths and training epochs recorded in a weight file or checkpoint. Throws
/// GsnetFileError naming the file when it is missing or not a GSNet file.
ModelInfo describeGsnetFile(const std::string& path);
/// The ModelInfo of a network of `config` trained for `epochs`.
ModelInfo describeModel(const GsnetConfig& config, int epochs);

/// The loss terms of a batch as doubles.
LossReport toLossReport(const GsnetLosses& losses);

}  // namespace graspscope::gsnet
