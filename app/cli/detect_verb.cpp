// graspscope: app/cli/detect_verb.cpp — `graspscope detect`: GSNet on any input render accepts, to
// a prediction bundle (GSNet's end_points keys) and optionally a GraspGroup.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "app/cli/cli_support.h"
#include "app/cli/verbs.h"
#include "app/session/detect_request.h"
#include "app/session/eval_flags.h"
#include "app/session/gsnet_plugin.h"
#include "engine/core/error.h"
#include "engine/core/log.h"
#include "engine/core/progress.h"
#include "io/dataset/eval_dataset.h"
#include "io/formats/atomic_file.h"
#include "io/formats/grasp_files.h"

namespace graspscope::app {
namespace {
namespace fs = std::filesystem;

struct DetectOptions {
  InputFlags input;
  std::string output, grasps, dump;
  FrameBatchFlags batch;  ///< with --dump
  DetectRequest request;
};

/// --dump: every selected frame of a dataset (or this shard's block of them) to
/// DUMP/scene_XXXX/<camera>/NNNN.npy, the layout eval reads.
void runDetectDataset(const DetectOptions& o) {
  if (!o.output.empty() || !o.grasps.empty())
    throw Error("--dump writes one GraspGroup per frame; -o and --grasps are for one input");
  const std::vector<std::pair<int, int>> items =
      datasetFrames(o.input.input, o.input.camera, o.batch.scenes, o.batch.frames, o.batch.shard);
  resolveModelPath(o.request.model);  // a missing model is reported before any frame is read
  Progress progress("detect " + o.input.camera, items.size());
  std::size_t written = 0, kept = 0;
  for (const auto& [scene, frame] : items) {
    const std::string path = io::dumpPath(o.dump, scene, o.input.camera, frame);
    if (!(o.batch.resume && fs::exists(path))) {
      InputFlags input = o.input;
      input.scene = scene;
      input.frame = frame;
      const io::LoadedInput in = io::loadInput(input.input, input.options());
      const DetectResult r = detectGrasps(o.request, networkInput(in, input));
      fs::create_directories(fs::path(path).parent_path());
      io::writeGraspGroup(path, r.bundle.grasps);  // atomic
      ++written;
    } else {
      ++kept;
    }
    progress.advance();
  }
  progress.finish();
  Log::info("wrote " + std::to_string(written) + " GraspGroups under " + o.dump + " (" +
            std::to_string(kept) + " kept)");
}

// GSNet learns from camera-frame clouds (z = depth). A cloud in a table frame (z up, e.g.
// builtin:tabletop or a merged scan) runs without error but finds little: say why.
void warnIfNotCameraFrame(const std::vector<Eigen::Vector3f>& points) {
  if (points.empty()) return;
  std::vector<float> z;
  z.reserve(points.size());
  for (const Eigen::Vector3f& p : points)
    z.push_back(p.z());
  std::nth_element(z.begin(), z.begin() + static_cast<long>(z.size() / 2), z.end());
  const float median = z[z.size() / 2];
  if (median >= 0.2f && median <= 2.5f) return;
  char text[64];
  std::snprintf(text, sizeof text, "%.3f", median);
  Log::warn(std::string("the points' median z is ") + text +
            " m: GSNet expects a cloud in the camera's frame (z = depth; GraspNet's frames "
            "0.3-1.2 m), and a cloud in another frame (z up from a table) finds few graspable "
            "points");
}

void runDetect(const DetectOptions& o) {
  checkDetectRequest(o.request);
  if (!o.dump.empty()) {
    runDetectDataset(o);
    return;
  }
  if (o.batch.any())
    throw Error("--shard, --scenes and --frames select dataset frames: they need --dump");
  if (o.output.empty()) throw Error("-o BUNDLE.npz is required (or --dump DIR for a dataset)");
  if (o.output.size() < 4 || o.output.substr(o.output.size() - 4) != ".npz")
    throw Error(o.output, "the bundle must be an .npz file");
  // Before the network runs: a bad output would only fail after the whole forward pass.
  checkOutputPath(o.output, {o.input.input, o.request.model}, ".npz");
  io::refuseNonRegularTarget(o.output);
  if (!o.grasps.empty()) {
    checkOutputPath(o.grasps, {o.input.input, o.request.model, o.output}, ".npy");
    io::refuseNonRegularTarget(o.grasps);
  }
  resolveModelPath(o.request.model);  // a missing model is reported before the input is read
  const io::LoadedInput in = io::loadInput(o.input.input, o.input.options());
  const DetectResult r = detectGrasps(o.request, networkInput(in, o.input));
  const io::PredictionBundle& bundle = r.bundle;
  const gsnet::ForwardStats& raw = r.stats;
  const gsnet::ModelInfo& info = r.info;
  const std::size_t collided = r.collided;
  for (const std::string& file : {o.output, o.grasps})
    if (const fs::path dir = fs::path(file).parent_path(); !file.empty() && !dir.empty())
      fs::create_directories(dir);
  io::writePredictionBundle(o.output, bundle, /*forwardPass=*/true);
  if (!o.grasps.empty()) io::writeGraspGroup(o.grasps, bundle.grasps);
  std::printf(
      "GSNet (%s, C = %d, %s weights): %zu points in, %zu graspable, %zu seeds, %zu grasps%s\n"
      "ms: sample %.0f, backbone %.0f, FPS %.0f, view %.0f, grouping %.0f, operation %.0f, "
      "decode %.0f\n",
      info.width.c_str(), info.seedDim, info.format.c_str(), bundle.points.size(),
      raw.graspableCount, bundle.seeds.size(), bundle.grasps.size(),
      o.request.collision ? (" after dropping " + std::to_string(collided) + " collided").c_str()
                          : "",
      raw.msSample, raw.msBackbone, raw.msFps, raw.msView, raw.msGroup, raw.msOperation,
      raw.msDecode);
  if (bundle.seeds.empty())
    Log::warn("no point was predicted graspable (objectness and graspness > 0.1): no grasps");
  warnIfNotCameraFrame(bundle.points);
  Log::info("wrote " + o.output + (o.grasps.empty() ? "" : " and " + o.grasps));
}

}  // namespace

void addDetectVerb(CLI::App& root) {
  auto o = std::make_shared<DetectOptions>();
  CLI::App* verb = root.add_subcommand(
      "detect", "GSNet grasp detection (LibTorch, CPU) on an input, to a prediction bundle");
  o->input.add(*verb);
  verb->add_option("--model", o->request.model,
                   "Weights written by graspscope train, or a graspness_implementation "
                   "checkpoint (torch.save .tar) (default: assets/models/gsnet_small.pt)");
  verb->add_option("--points", o->request.points, "Points sampled from the cloud (GSNet: 15000)")
      ->capture_default_str()
      ->check(positiveInteger());
  verb->add_option("--seed", o->request.seed, "Seed of that sampling")
      ->capture_default_str()
      ->check(nonNegativeInteger());
  verb->add_flag("--collision", o->request.collision,
                 "Drop grasps the model-free collision detector rejects (voxel 0.01)");
  verb->add_flag("--as-sampled", o->request.asSampled,
                 "The input already is the network's input (e.g. a reference's sampled "
                 "points): feed every point in order, no sampling (--points, --seed ignored)");
  verb->add_flag("--uniform-seeds", o->request.uniformSeeds,
                 "Ablation: FPS seeds over all points instead of the graspable ones");
  verb->add_option("-o,--output", o->output,
                   "Prediction bundle .npz (GSNet end_points keys); required unless --dump");
  verb->add_option("--dump", o->dump,
                   "INPUT is a dataset root: detect every frame (of --camera, --scenes, --frames) "
                   "into DUMP/scene_XXXX/<camera>/NNNN.npy, the GraspGroup layout eval reads");
  addFrameBatchFlags(*verb, o->batch, "--dump", "GraspGroups");
  verb->add_option("--grasps", o->grasps, "Also write the grasps as a GraspGroup .npy");
  verb->callback([o] { runDetect(*o); });
}

}  // namespace graspscope::app
