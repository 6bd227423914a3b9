// graspscope: app/session/gsnet_plugin.cpp
#include "app/session/gsnet_plugin.h"

#include <cstdlib>
#include <filesystem>

#include "engine/core/error.h"
#include "engine/core/parallel.h"
#include "engine/graspness/workspace_mask.h"
#include "io/dataset/graspness_files.h"
#include "io/dataset/graspnet_layout.h"
#include "io/formats/install_layout.h"
#include "io/formats/plugin_loader.h"

namespace graspscope::app {
namespace {
// Beside the binary in share/graspscope/: the build tree and every install copy it there.
constexpr const char* kDefaultModel = "models/gsnet_small.pt";
}  // namespace
namespace fs = std::filesystem;

const gsnet::GsnetPluginApi& gsnetPlugin() {
  static const gsnet::GsnetPluginApi* api = [] {
    // libgomp and OpenBLAS read these once, when they are loaded with the plugin; a user's
    // own settings win.
    setenv("OMP_WAIT_POLICY", "PASSIVE", 0);
    setenv("OPENBLAS_NUM_THREADS", "1", 0);
    using Entry = const gsnet::GsnetPluginApi* (*)();
    const auto entry = reinterpret_cast<Entry>(
        io::pluginSymbol(gsnet::kGsnetPluginLibrary, gsnet::kGsnetPluginSymbol));
    const gsnet::GsnetPluginApi* a = entry();
    if (!a || a->abiVersion != gsnet::GsnetPluginApi{}.abiVersion)
      throw Error(gsnet::kGsnetPluginLibrary,
                  "was built from another version of graspscope (plugin ABI mismatch); rebuild");
    return a;
  }();
  return *api;
}

gsnet::ModelInfo describeModel(const std::string& modelPath) {
  try {
    return gsnetPlugin().describe(modelPath);
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw Error(e.what());
  }
}

std::string defaultModelPath() {
  return io::findDataFile(kDefaultModel);
}

std::string resolveModelPath(const std::string& path) {
  if (path.empty() || path == "default") {
    std::string tried;
    const std::string p = io::findDataFile(kDefaultModel, &tried);
    if (p.empty())
      throw Error("the shipped GSNet model (share/graspscope/" + std::string(kDefaultModel) +
                  ") is missing; looked in " + tried +
                  ". Set GRASPSCOPE_DATA_DIR, train one with graspscope train or pass --model");
    return p;
  }
  if (!fs::is_regular_file(path)) throw Error(path, "no such model file");
  return path;
}

std::vector<Eigen::Vector3f> networkInput(const io::LoadedInput& input, const InputFlags& flags) {
  const PointCloud& cloud = input.cloud;
  // An imported capture not yet annotated has no label image: its cloud was already cut to its
  // workspace_mask/ (the demo's mask), which stands in for GraspNet's label-based one.
  if (!io::GraspNetLayout::looksLikeDataset(flags.input) || !input.frame ||
      input.frame->label.empty() || input.pixelIndex.size() != cloud.size())
    return cloud.positions;
  const io::GraspNetLayout layout(flags.input);
  const std::vector<std::uint8_t> mask = graspnetFrameMask(
      *input.frame, io::cameraToTable(layout, flags.scene, flags.camera, flags.frame));
  std::vector<Eigen::Vector3f> kept;
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (mask[static_cast<std::size_t>(input.pixelIndex[i])]) kept.push_back(cloud.positions[i]);
  return kept;
}

io::PredictionBundle predictBundle(const std::string& modelPath,
                                   const std::vector<Eigen::Vector3f>& cloud,
                                   const gsnet::InferenceOptions& options,
                                   gsnet::ForwardStats* stats) {
  if (cloud.empty()) throw Error(modelPath, "GSNet needs at least one input point");
  gsnet::GsnetOutput out;
  gsnet::InferenceOptions o = options;
  if (o.threads == 0) o.threads = threadLimit();  // --threads / threads= reach LibTorch too
  try {
    gsnetPlugin().predict(modelPath, cloud, o, out);
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw Error(e.what());
  }
  if (stats) *stats = out;
  io::PredictionBundle b{std::move(static_cast<gsnet::EndPoints&>(out)), modelPath};
  return b;
}

}  // namespace graspscope::app
