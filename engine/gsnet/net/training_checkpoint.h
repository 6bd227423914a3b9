// graspscope: engine/gsnet/net/training_checkpoint.h — the files `train` keeps in its output
// folder (epoch_NN.pt, last.pt, model.pt) and resuming from last.pt, at an epoch boundary or in
// the middle of an epoch.
#pragma once

#include <torch/torch.h>

#include <cstddef>
#include <filesystem>

#include "engine/gsnet/gsnet_api.h"
#include "engine/gsnet/net/gsnet_model.h"

namespace graspscope::gsnet {

/// Where a training run stands: `epochsDone` complete epochs plus `stepInEpoch` optimiser steps
/// of the next one (0 at an epoch boundary), and the running sum of that epoch's step losses
/// (each weighted 1/stepsPerEpoch) so a resumed epoch reports the same mean.
struct TrainingPosition {
  int epochsDone = 0;
  std::size_t stepInEpoch = 0;
  std::size_t stepsPerEpoch = 0;
  LossReport epochSum;
};

/// Writes checkpoints of one network and optimiser into a folder, each file through a temporary
/// name in the same folder renamed into place (a crash or a full disk leaves the old file).
class CheckpointWriter {
 public:
  /// Reads saveGsnet's format and config records once, so checkpoints carry exactly the header
  /// weight files have (loadGsnet, readGsnetConfig and `info` read checkpoints too).
  CheckpointWriter(GsnetNet& net, torch::optim::Adam& optimizer, std::filesystem::path dir);

  /// At an epoch boundary: epoch_{epochsDone:02}.pt and last.pt (weights, Adam state, position)
  /// and model.pt (weights and epochs done).
  void writeEpoch(const TrainingPosition& at);
  /// Inside an epoch (every TrainRequest::checkpointEvery steps, and on a stop request):
  /// last.pt and model.pt only; no epoch_NN.pt is written for an unfinished epoch.
  void writeMidEpoch(const TrainingPosition& at);

 private:
  void write(const std::filesystem::path& file, const TrainingPosition& at, bool withOptimizer);

  GsnetNet& net_;
  torch::optim::Adam& optimizer_;
  std::filesystem::path dir_;
  torch::Tensor format_, config_;
};

/// Loads weights, Adam state and the position of a checkpoint written by CheckpointWriter (or by
/// graspscope before mid-epoch checkpoints: those resume at their epoch boundary). Throws
/// GsnetFileError naming the file when it holds no training state.
TrainingPosition resumeTraining(GsnetNet& net, torch::optim::Adam& optimizer,
                                const std::filesystem::path& last);

}  // namespace graspscope::gsnet
