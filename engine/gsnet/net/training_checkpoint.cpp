// graspscope: engine/gsnet/net/training_checkpoint.cpp — train's checkpoint files and resume.
#include "engine/gsnet/net/training_checkpoint.h"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <functional>
#include <string>

namespace graspscope::gsnet {
namespace fs = std::filesystem;
namespace {

constexpr const char* kEpochKey = "gsnet_epoch";  // also read by readGsnetEpochs
constexpr const char* kOptimizerKey = "optimizer";
constexpr const char* kStepKey = "gsnet_step_in_epoch";
constexpr const char* kStepsPerEpochKey = "gsnet_steps_per_epoch";
constexpr const char* kEpochSumKey = "gsnet_epoch_loss_sum";

torch::Tensor sumTensor(const LossReport& s) {
  return torch::tensor({s.total, s.objectness, s.graspness, s.view, s.score, s.width, s.rankError,
                        s.objectnessAccuracy},
                       torch::kDouble);
}

LossReport sumFrom(const torch::Tensor& t, const fs::path& file) {
  if (t.numel() != 8 || t.scalar_type() != torch::kDouble)
    throw GsnetFileError("gsnet: " + file.string() + ": bad epoch loss record");
  const double* v = t.data_ptr<double>();
  LossReport s;
  s.total = v[0];
  s.objectness = v[1];
  s.graspness = v[2];
  s.view = v[3];
  s.score = v[4];
  s.width = v[5];
  s.rankError = v[6];
  s.objectnessAccuracy = v[7];
  return s;
}

torch::Tensor count(std::size_t n) {
  return torch::tensor({static_cast<std::int64_t>(n)}, torch::kLong);
}

// One integer record; anything else is a damaged file (item() would throw c10::Error).
std::int64_t integerRecord(const torch::Tensor& t, const char* key, const fs::path& file) {
  if (t.numel() != 1 || !c10::isIntegralType(t.scalar_type(), /*includeBool=*/false) ||
      t.item<std::int64_t>() < 0)
    throw GsnetFileError("gsnet: " + file.string() + ": bad " + key + " record");
  return t.item<std::int64_t>();
}

void writeAtomically(const fs::path& path,
                     const std::function<void(torch::serialize::OutputArchive&)>& fill) {
  torch::serialize::OutputArchive archive;
  fill(archive);
  const fs::path tmp =
      path.parent_path() / ("." + path.filename().string() + "." + std::to_string(::getpid()));
  try {
    archive.save_to(tmp.string());
    // As io::commitFile does (the plugin stays below io/): the bytes, then the rename, on disk
    // before a checkpoint counts as written, so a power cut leaves the old one or the new one.
    const int fd = ::open(tmp.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0 || ::fsync(fd) != 0) {
      if (fd >= 0) ::close(fd);
      throw std::runtime_error("fsync failed");
    }
    ::close(fd);
    fs::rename(tmp, path);
    if (const int dir = ::open(path.parent_path().empty() ? "." : path.parent_path().c_str(),
                               O_RDONLY | O_DIRECTORY | O_CLOEXEC);
        dir >= 0) {
      ::fsync(dir);
      ::close(dir);
    }
  } catch (const std::exception& e) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw GsnetFileError("gsnet: " + path.string() + ": cannot write (" +
                         std::string(e.what()).substr(0, 200) + ")");
  }
}

}  // namespace

CheckpointWriter::CheckpointWriter(GsnetNet& net, torch::optim::Adam& optimizer, fs::path dir)
    : net_(net), optimizer_(optimizer), dir_(std::move(dir)) {
  const fs::path tmp = dir_ / (".header." + std::to_string(::getpid()) + ".tmp");
  saveGsnet(net_, tmp.string());
  {
    torch::serialize::InputArchive a;
    a.load_from(tmp.string());
    a.read("gsnet_format", format_);
    a.read("gsnet_config", config_);
  }
  fs::remove(tmp);
  format_ = format_.clone();
  config_ = config_.clone();
}

void CheckpointWriter::write(const fs::path& file, const TrainingPosition& at, bool withOptimizer) {
  writeAtomically(file, [&](torch::serialize::OutputArchive& a) {
    a.write("gsnet_format", format_);
    a.write("gsnet_config", config_);
    torch::serialize::OutputArchive model;
    net_->save(model);
    a.write("model", model);
    a.write(kEpochKey, count(static_cast<std::size_t>(at.epochsDone)));
    if (!withOptimizer) return;
    torch::serialize::OutputArchive optimizer;
    optimizer_.save(optimizer);
    a.write(kOptimizerKey, optimizer);
    a.write(kStepKey, count(at.stepInEpoch));
    a.write(kStepsPerEpochKey, count(at.stepsPerEpoch));
    a.write(kEpochSumKey, sumTensor(at.epochSum));
  });
}

void CheckpointWriter::writeEpoch(const TrainingPosition& at) {
  char name[32];
  std::snprintf(name, sizeof name, "epoch_%02d.pt", at.epochsDone);
  write(dir_ / name, at, true);
  write(dir_ / "last.pt", at, true);
  write(dir_ / "model.pt", at, false);
}

void CheckpointWriter::writeMidEpoch(const TrainingPosition& at) {
  write(dir_ / "last.pt", at, true);
  write(dir_ / "model.pt", at, false);
}

TrainingPosition resumeTraining(GsnetNet& net, torch::optim::Adam& optimizer,
                                const fs::path& last) {
  loadGsnetWeights(net, last.string());
  torch::serialize::InputArchive a;
  a.load_from(last.string());
  torch::Tensor epoch;
  torch::serialize::InputArchive state;
  if (!a.try_read(kEpochKey, epoch) || !a.try_read(kOptimizerKey, state))
    throw GsnetFileError("gsnet: " + last.string() +
                         ": a weight file without training state, not a checkpoint to resume");
  optimizer.load(state);
  TrainingPosition at;
  at.epochsDone = static_cast<int>(integerRecord(epoch, kEpochKey, last));
  torch::Tensor step, steps, sum;
  if (a.try_read(kStepKey, step) && a.try_read(kStepsPerEpochKey, steps) &&
      a.try_read(kEpochSumKey, sum)) {
    at.stepInEpoch = static_cast<std::size_t>(integerRecord(step, kStepKey, last));
    at.stepsPerEpoch = static_cast<std::size_t>(integerRecord(steps, kStepsPerEpochKey, last));
    at.epochSum = sumFrom(sum, last);
  }
  return at;
}

}  // namespace graspscope::gsnet
