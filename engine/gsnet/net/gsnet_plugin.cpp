// graspscope: engine/gsnet/net/gsnet_plugin.cpp — the dlopen entry point of
// libgraspscope_gsnet_net.so: GsnetPluginApi over inference, training and weight files.
#include <torch/torch.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>

#include "engine/gsnet/gsnet_api.h"
#include "engine/gsnet/net/gsnet_checkpoint.h"
#include "engine/gsnet/net/gsnet_inference.h"
#include "engine/gsnet/net/gsnet_training.h"
#include "engine/gsnet/net/torch_pickle.h"

namespace graspscope::gsnet {
namespace {
namespace fs = std::filesystem;

// c10::Error is no std::runtime_error and its what() carries a backtrace: the API promises
// runtime_error with a short message.
template <class F>
auto guarded(F&& f, unsigned threads = 0) -> decltype(f()) {
  const TorchThreadScope scope(threads);  // initGsnetRuntime, and the caller's counts kept
  try {
    return f();
  } catch (const std::runtime_error&) {
    throw;
  } catch (const c10::Error& e) {
    throw std::runtime_error(std::string("gsnet: ") + e.what_without_backtrace());
  } catch (const std::exception& e) {
    throw std::runtime_error(e.what());
  }
}

// A published checkpoint (torch.save) rather than graspscope's own weight file; unreadable
// files are left to the loaders, which name the problem.
bool isTorchSave(const std::string& path) {
  try {
    return weightFileKind(path) == WeightFileKind::TorchSave;
  } catch (const TorchSaveError&) {
    return false;
  }
}

// Models are loaded once per path (a render of many frames must not reload) and reloaded only
// when the file's size or modification time changes (a training run rewrote model.pt).
struct CachedModel {
  GsnetNet net{nullptr};
  ModelInfo info;  ///< from the same read as the weights (widths, epochs, format)
  fs::file_time_type mtime;
  std::uintmax_t size = 0;
};
std::mutex cacheMutex;
std::map<std::string, CachedModel> cache;

GsnetNet& cachedModel(const std::string& path) {
  std::error_code ec;
  const auto mtime = fs::last_write_time(path, ec);
  const auto size = ec ? 0 : fs::file_size(path, ec);
  if (ec)
    throw GsnetFileError("gsnet: " + path + ": cannot open the weight file (" + ec.message() + ")");
  CachedModel& entry = cache[path];
  if (!entry.net || entry.mtime != mtime || entry.size != size) {
    entry.net = nullptr;
    if (isTorchSave(path)) {
      int epoch = 0;
      entry.net = loadReferenceCheckpoint(path, &epoch);
      entry.info = describeModel(entry.net->config(), epoch);
      entry.info.format = "graspness_implementation";
    } else {
      int epochs = 0;
      entry.net = loadGsnet(path, &epochs);
      entry.info = describeModel(entry.net->config(), epochs);
    }
    entry.net->eval();
    entry.mtime = mtime;
    entry.size = size;
  }
  return entry.net;
}

void predictEntry(const std::string& modelPath, const std::vector<Eigen::Vector3f>& cloud,
                  const InferenceOptions& options, GsnetOutput& out) {
  guarded(
      [&] {
        std::lock_guard lock(cacheMutex);
        predictGsnet(cachedModel(modelPath), cloud, options, out);
      },
      options.threads);
}

void trainEntry(const TrainRequest& request, const SampleSource& samples,
                const TrainCallbacks& callbacks) {
  guarded([&] { trainGsnet(request, samples, callbacks); }, request.threads);
}

void evaluateEntry(const std::string& modelPath, const SampleSource& samples, std::size_t count,
                   LossReport& mean, double& viewRankError, unsigned threads) {
  guarded(
      [&] {
        std::lock_guard lock(cacheMutex);
        evaluateGsnet(cachedModel(modelPath), samples, count, mean, viewRankError);
      },
      threads);
}

ModelInfo describeEntry(const std::string& modelPath) {
  return guarded([&] {
    // Described by loading it into the cache that the forward pass then uses: `detect` reads
    // the weight file once (a torch.save checkpoint's widths are its tensor shapes anyway).
    std::lock_guard lock(cacheMutex);
    cachedModel(modelPath);
    return cache[modelPath].info;
  });
}

}  // namespace
}  // namespace graspscope::gsnet

/// The plugin's entry point (kGsnetPluginSymbol); the table lives as long as the library.
extern "C" __attribute__((visibility("default"))) const graspscope::gsnet::GsnetPluginApi*
graspscopeGsnetPlugin() {
  using namespace graspscope::gsnet;
  static const GsnetPluginApi api{.abiVersion = GsnetPluginApi{}.abiVersion,
                                  .predict = &predictEntry,
                                  .train = &trainEntry,
                                  .evaluate = &evaluateEntry,
                                  .describe = &describeEntry};
  return &api;
}
