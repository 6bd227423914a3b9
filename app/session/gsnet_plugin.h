// graspscope: app/session/gsnet_plugin.h — the GSNet plugin (LibTorch) as the verbs use it: loaded
// on first use, with a model found by default in assets/models/.
#pragma once

#include <string>
#include <vector>

#include "app/session/request_parsing.h"
#include "engine/gsnet/gsnet_api.h"
#include "io/dataset/input.h"
#include "io/formats/prediction_bundle.h"

namespace graspscope::app {

/// The plugin's entry points. The first call sets the thread policy torch and OpenBLAS read at
/// load time (passive OpenMP waits, one OpenBLAS thread: on two cores their spinning threads
/// made a forward pass 4–6× slower) and dlopens libgraspscope_gsnet_net.so. Throws
/// graspscope::Error with the places searched when it is missing.
const gsnet::GsnetPluginApi& gsnetPlugin();

/// The plugin's describe() with its errors (a weight file that cannot be used) as
/// graspscope::Error, so that the CLI exits 1 naming the file.
gsnet::ModelInfo describeModel(const std::string& modelPath);

/// The model `render --model`, `detect` and the README use when none is given: the small model
/// trained on our synthetic scenes, assets/models/gsnet_small.pt.
std::string defaultModelPath();
/// `path`, or the default model for "" / "default"; throws naming the file when it is missing.
std::string resolveModelPath(const std::string& path);

/// The cloud GSNet sees for an input: a dataset frame's GraspNet-masked cloud (depth > 0 and
/// the workspace box, as in training), otherwise every point of the input.
std::vector<Eigen::Vector3f> networkInput(const io::LoadedInput& input, const InputFlags& flags);

/// One forward pass as a prediction bundle (GSNet's end_points, moved, not copied), for the
/// viewer and files; `stats` receives the stage timings and the graspable count.
io::PredictionBundle predictBundle(const std::string& modelPath,
                                   const std::vector<Eigen::Vector3f>& cloud,
                                   const gsnet::InferenceOptions& options,
                                   gsnet::ForwardStats* stats = nullptr);

}  // namespace graspscope::app
