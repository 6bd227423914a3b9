// graspscope: app/detect_verb.cpp — `graspscope detect`: GSNet on any input render accepts, to
// a prediction bundle (GSNet's end_points keys) and optionally a GraspGroup.
#include <cstdio>
#include <filesystem>
#include <memory>

#include "app/cli_support.h"
#include "app/gsnet_plugin.h"
#include "app/verbs.h"
#include "engine/core/error.h"
#include "engine/core/log.h"
#include "engine/grasp/model_free_collision.h"
#include "io/atomic_file.h"
#include "io/grasp_files.h"

namespace graspscope::app {
namespace {
namespace fs = std::filesystem;

struct DetectOptions {
  InputFlags input;
  std::string model, output, grasps;
  std::size_t points = 15000;
  std::uint32_t seed = 0;
  bool collision = false, uniformSeeds = false, asSampled = false;
  double collisionVoxel = 0.01;
};

void runDetect(const DetectOptions& o) {
  if (o.output.size() < 4 || o.output.substr(o.output.size() - 4) != ".npz")
    throw Error(o.output, "the bundle must be an .npz file");
  if (o.points < 1024 || o.points > 200000) throw Error("--points must be between 1024 and 200000");
  // Before the network runs: a bad output would only fail after the whole forward pass.
  checkOutputPath(o.output, {o.input.input, o.model}, ".npz");
  io::refuseNonRegularTarget(o.output);
  if (!o.grasps.empty()) {
    checkOutputPath(o.grasps, {o.input.input, o.model, o.output}, ".npy");
    io::refuseNonRegularTarget(o.grasps);
  }
  const std::string model = resolveModelPath(o.model);
  const gsnet::ModelInfo info = describeModel(model);
  const io::LoadedInput in = io::loadInput(o.input.input, o.input.options());
  const std::vector<Eigen::Vector3f> cloud = networkInput(in, o.input);
  gsnet::InferenceOptions opt;
  opt.points = o.points;
  opt.seed = o.seed;
  opt.uniformSeeds = o.uniformSeeds;
  opt.asSampled = o.asSampled;
  gsnet::GsnetOutput raw;
  io::PredictionBundle bundle = predictBundle(model, cloud, opt, &raw);
  std::size_t collided = 0;
  if (o.collision && !bundle.grasps.empty()) {
    // graspness_implementation's test-time filter: the model-free detector on the input
    // cloud (voxel 0.01, approach 0.05, threshold 0.01), collided grasps dropped.
    std::vector<Eigen::Vector3d> scene;
    for (const auto& p : cloud)
      scene.push_back(p.cast<double>());
    const ModelFreeCollisionDetector detector(scene, o.collisionVoxel,
                                              io::defaultGripperSpec().detector);
    const auto verdicts = detector.detect(bundle.grasps);
    GraspGroup kept;
    for (std::size_t i = 0; i < verdicts.size(); ++i) {
      if (verdicts[i].collides)
        ++collided;
      else
        kept.push_back(bundle.grasps[i]);
    }
    bundle.grasps = std::move(kept);
  }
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
  verb->add_option("-o,--output", o->output, "Prediction bundle .npz (GSNet end_points keys)")
      ->required();
  verb->add_option("--grasps", o->grasps, "Also write the grasps as a GraspGroup .npy");
  verb->callback([o] { runDetect(*o); });
}

}  // namespace graspscope::app
