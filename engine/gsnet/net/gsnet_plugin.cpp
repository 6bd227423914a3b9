// graspscope: engine/gsnet/net/gsnet_plugin.cpp — the dlopen entry point of
// libgraspscope_gsnet_net.so: GsnetPluginApi over inference, training and weight files.
#include <dlfcn.h>
#include <torch/torch.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>

#include "engine/gsnet/gsnet_api.h"
#include "engine/gsnet/net/gsnet_inference.h"
#include "engine/gsnet/net/gsnet_training.h"

namespace graspscope::gsnet {
namespace {
namespace fs = std::filesystem;

// Intra-op threads from GRASPSCOPE_TORCH_THREADS (default 2, the VM's cores). OpenBLAS's own
// pthread pool fights torch's OpenMP workers (a paper-width forward goes from ~1.1 s to ~7 s);
// the app sets OPENBLAS_NUM_THREADS=1 and OMP_WAIT_POLICY=PASSIVE before dlopen, and here we also
// pin OpenBLAS to one thread at run time when the library exports the setter (looked up with
// dlsym so the plugin does not depend on OpenBLAS being the BLAS).
void initThreads() {
  static std::once_flag once;
  std::call_once(once, [] {
    const char* n = std::getenv("GRASPSCOPE_TORCH_THREADS");
    at::set_num_threads(n != nullptr ? std::max(1, std::atoi(n)) : 2);
    using SetThreads = void (*)(int);
    if (auto* set = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads")))
      set(1);
  });
}

// c10::Error is no std::runtime_error and its what() carries a backtrace: the API promises
// runtime_error with a short message.
template <class F>
auto guarded(F&& f) -> decltype(f()) {
  initThreads();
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

// Models are loaded once per path (a render of many frames must not reload) and reloaded only
// when the file's size or modification time changes (a training run rewrote model.pt).
struct CachedModel {
  GsnetNet net{nullptr};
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
    entry.net = loadGsnet(path);
    entry.net->eval();
    entry.mtime = mtime;
    entry.size = size;
  }
  return entry.net;
}

void predictEntry(const std::string& modelPath, const std::vector<Eigen::Vector3f>& cloud,
                  const InferenceOptions& options, GsnetOutput& out) {
  guarded([&] {
    std::lock_guard lock(cacheMutex);
    predictGsnet(cachedModel(modelPath), cloud, options, out);
  });
}

void trainEntry(const TrainRequest& request, const SampleSource& samples,
                const TrainCallbacks& callbacks) {
  guarded([&] { trainGsnet(request, samples, callbacks); });
}

void evaluateEntry(const std::string& modelPath, const SampleSource& samples, std::size_t count,
                   LossReport& mean, double& viewRankError) {
  guarded([&] {
    std::lock_guard lock(cacheMutex);
    evaluateGsnet(cachedModel(modelPath), samples, count, mean, viewRankError);
  });
}

ModelInfo describeEntry(const std::string& modelPath) {
  return guarded([&] { return describeGsnetFile(modelPath); });
}

}  // namespace
}  // namespace graspscope::gsnet

/// The plugin's entry point (kGsnetPluginSymbol); the table lives as long as the library.
extern "C" __attribute__((visibility("default"))) const graspscope::gsnet::GsnetPluginApi*
graspscopeGsnetPlugin() {
  using namespace graspscope::gsnet;
  static const GsnetPluginApi api{.abiVersion = 1,
                                  .predict = &predictEntry,
                                  .train = &trainEntry,
                                  .evaluate = &evaluateEntry,
                                  .describe = &describeEntry};
  return &api;
}
