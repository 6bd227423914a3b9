// graspscope: app/detect_verb.cpp — `graspscope detect`: GSNet on any input render accepts, to
// a prediction bundle (GSNet's end_points keys) and optionally a GraspGroup.
#include <cstdio>
#include <filesystem>
#include <memory>

#include "app/cli_support.h"
#include "app/eval_flags.h"
#include "app/gsnet_plugin.h"
#include "app/verbs.h"
#include "engine/core/error.h"
#include "engine/core/log.h"
#include "engine/core/progress.h"
#include "engine/grasp/model_free_collision.h"
#include "io/atomic_file.h"
#include "io/eval_dataset.h"
#include "io/grasp_files.h"

namespace graspscope::app {
namespace {
namespace fs = std::filesystem;

struct DetectOptions {
  InputFlags input;
  std::string model, output, grasps, dump, scenes, frames, shard;
  std::size_t points = 15000;
  std::uint32_t seed = 0;
  bool collision = false, uniformSeeds = false, asSampled = false, resume = false;
  double collisionVoxel = 0.01;
};

struct Detection {
  io::PredictionBundle bundle;
  gsnet::GsnetOutput raw;
  std::size_t collided = 0;
};

/// GSNet on one input, then (with --collision) graspness_implementation's test-time filter:
/// the model-free detector on the input cloud (voxel 0.01, approach 0.05, threshold 0.01),
/// collided grasps dropped.
Detection detect(const DetectOptions& o, const std::string& model, const InputFlags& input) {
  const io::LoadedInput in = io::loadInput(input.input, input.options());
  const std::vector<Eigen::Vector3f> cloud = networkInput(in, input);
  gsnet::InferenceOptions opt;
  opt.points = o.points;
  opt.seed = o.seed;
  opt.uniformSeeds = o.uniformSeeds;
  opt.asSampled = o.asSampled;
  Detection d;
  d.bundle = predictBundle(model, cloud, opt, &d.raw);
  if (o.collision && !d.bundle.grasps.empty()) {
    std::vector<Eigen::Vector3d> scene;
    for (const auto& p : cloud)
      scene.push_back(p.cast<double>());
    const ModelFreeCollisionDetector detector(scene, o.collisionVoxel,
                                              io::defaultGripperSpec().detector);
    const auto verdicts = detector.detect(d.bundle.grasps);
    GraspGroup kept;
    for (std::size_t i = 0; i < verdicts.size(); ++i) {
      if (verdicts[i].collides)
        ++d.collided;
      else
        kept.push_back(d.bundle.grasps[i]);
    }
    d.bundle.grasps = std::move(kept);
  }
  return d;
}

/// --dump: every selected frame of a dataset (or this shard's block of them) to
/// DUMP/scene_XXXX/<camera>/NNNN.npy, the layout eval reads.
void runDetectDataset(const DetectOptions& o) {
  if (!o.output.empty() || !o.grasps.empty())
    throw Error("--dump writes one GraspGroup per frame; -o and --grasps are for one input");
  const std::vector<std::pair<int, int>> items =
      datasetFrames(o.input.input, o.input.camera, o.scenes, o.frames, o.shard);
  const std::string model = resolveModelPath(o.model);
  Progress progress("detect " + o.input.camera, items.size());
  std::size_t written = 0, kept = 0;
  for (const auto& [scene, frame] : items) {
    const std::string path = io::dumpPath(o.dump, scene, o.input.camera, frame);
    if (!(o.resume && fs::exists(path))) {
      InputFlags input = o.input;
      input.scene = scene;
      input.frame = frame;
      const Detection d = detect(o, model, input);
      fs::create_directories(fs::path(path).parent_path());
      io::writeGraspGroup(path, d.bundle.grasps);  // atomic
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

void runDetect(const DetectOptions& o) {
  if (o.points < 1024 || o.points > 200000) throw Error("--points must be between 1024 and 200000");
  if (!o.dump.empty()) {
    runDetectDataset(o);
    return;
  }
  if (!o.shard.empty() || !o.scenes.empty() || !o.frames.empty())
    throw Error("--shard, --scenes and --frames select dataset frames: they need --dump");
  if (o.output.empty()) throw Error("-o BUNDLE.npz is required (or --dump DIR for a dataset)");
  if (o.output.size() < 4 || o.output.substr(o.output.size() - 4) != ".npz")
    throw Error(o.output, "the bundle must be an .npz file");
  // Before the network runs: a bad output would only fail after the whole forward pass.
  checkOutputPath(o.output, {o.input.input, o.model}, ".npz");
  io::refuseNonRegularTarget(o.output);
  if (!o.grasps.empty()) {
    checkOutputPath(o.grasps, {o.input.input, o.model, o.output}, ".npy");
    io::refuseNonRegularTarget(o.grasps);
  }
  const std::string model = resolveModelPath(o.model);
  const gsnet::ModelInfo info = describeModel(model);
  Detection d = detect(o, model, o.input);
  io::PredictionBundle& bundle = d.bundle;
  const gsnet::GsnetOutput& raw = d.raw;
  const std::size_t collided = d.collided;
  for (const std::string& file : {o.output, o.grasps})
    if (const fs::path dir = fs::path(file).parent_path(); !file.empty() && !dir.empty())
      fs::create_directories(dir);
  io::writePredictionBundle(o.output, bundle);
  if (!o.grasps.empty()) io::writeGraspGroup(o.grasps, bundle.grasps);
  std::printf(
      "GSNet (%s, C = %d, %s weights): %zu points in, %zu graspable, %zu seeds, %zu grasps%s\n"
      "ms: sample %.0f, backbone %.0f, FPS %.0f, view %.0f, grouping %.0f, operation %.0f, "
      "decode %.0f\n",
      info.width.c_str(), info.seedDim, info.format.c_str(), raw.points.size(), raw.graspableCount,
      raw.seeds.size(), bundle.grasps.size(),
      o.collision ? (" after dropping " + std::to_string(collided) + " collided").c_str() : "",
      raw.msSample, raw.msBackbone, raw.msFps, raw.msView, raw.msGroup, raw.msOperation,
      raw.msDecode);
  if (raw.seeds.empty())
    Log::warn("no point was predicted graspable (objectness and graspness > 0.1): no grasps");
  Log::info("wrote " + o.output + (o.grasps.empty() ? "" : " and " + o.grasps));
}

}  // namespace

void addDetectVerb(CLI::App& root) {
  auto o = std::make_shared<DetectOptions>();
  CLI::App* verb = root.add_subcommand(
      "detect", "GSNet grasp detection (LibTorch, CPU) on an input, to a prediction bundle");
  o->input.add(*verb);
  verb->add_option("--model", o->model,
                   "Weights written by graspscope train, or a graspness_implementation "
                   "checkpoint (torch.save .tar) (default: assets/models/gsnet_small.pt)");
  verb->add_option("--points", o->points, "Points sampled from the cloud (GSNet: 15000)")
      ->capture_default_str();
  verb->add_option("--seed", o->seed, "Seed of that sampling")->capture_default_str();
  verb->add_flag("--collision", o->collision,
                 "Drop grasps the model-free collision detector rejects (voxel 0.01)");
  verb->add_flag("--as-sampled", o->asSampled,
                 "The input already is the network's input (e.g. a reference's sampled "
                 "points): feed every point in order, no sampling (--points, --seed ignored)");
  verb->add_flag("--uniform-seeds", o->uniformSeeds,
                 "Ablation: FPS seeds over all points instead of the graspable ones");
  verb->add_option("-o,--output", o->output,
                   "Prediction bundle .npz (GSNet end_points keys); required unless --dump");
  verb->add_option("--dump", o->dump,
                   "INPUT is a dataset root: detect every frame (of --camera, --scenes, --frames) "
                   "into DUMP/scene_XXXX/<camera>/NNNN.npy, the GraspGroup layout eval reads");
  verb->add_option("--scenes", o->scenes, "With --dump: scenes A:B (B excluded) or one id");
  verb->add_option("--frames", o->frames, "With --dump: frames A:B (B excluded) or one id");
  verb->add_flag("--resume", o->resume, "With --dump: keep GraspGroups that already exist");
  verb->add_option("--shard", o->shard,
                   shardHelp("frames (scene by scene)", "") +
                       " With --dump; the files are per frame, so no merge is needed.");
  verb->add_option("--grasps", o->grasps, "Also write the grasps as a GraspGroup .npy");
  verb->callback([o] { runDetect(*o); });
}

}  // namespace graspscope::app
