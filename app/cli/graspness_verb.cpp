// graspscope: app/cli/graspness_verb.cpp — `graspscope graspness`: ground-truth point graspness of
// dataset frames, written where graspness_implementation writes it.
#include <filesystem>
#include <memory>
#include <optional>
#include <sstream>

#include "app/cli/cli_support.h"
#include "app/cli/verbs.h"
#include "app/session/eval_flags.h"
#include "app/session/grasp_requests.h"
#include "engine/core/error.h"
#include "engine/core/log.h"
#include "engine/core/progress.h"
#include "io/dataset/graspness_files.h"

namespace graspscope::app {
namespace {

struct GraspnessFlags {
  std::string root, camera = "kinect", scenes, frames, measure = "feasible", shard;
  double friction = 0.8;
  bool objectLevel = false, resume = false;
};

std::string formatNumber(double v) {
  std::ostringstream text;
  text << v;
  return text.str();
}

void runGraspness(const GraspnessFlags& f) {
  const io::GraspnessOptions o = graspnessOptions(f.friction, f.measure, f.objectLevel, f.camera);
  if (!io::GraspNetLayout::looksLikeDataset(f.root))
    throw Error(f.root, "is not a dataset root (no scenes/ folder)");
  const io::GraspNetLayout layout(f.root);
  // The unsharded order, or this shard's contiguous block of it (engine/core/shard.h).
  const std::vector<std::pair<int, int>> items =
      datasetFrames(f.root, f.camera, f.scenes, f.frames, f.shard);
  if (!f.shard.empty())
    Log::info("shard " + f.shard + ": " + std::to_string(items.size()) + " frames");
  Progress progress("graspness (" + f.camera + ")", items.size());
  std::size_t written = 0, skipped = 0, constant = 0;
  std::optional<io::SceneGraspness> scene;  // once per scene, reused by every frame
  for (const auto& [s, frame] : items) {
    const std::string path = layout.graspnessPath(s, f.camera, frame);
    if (f.resume && std::filesystem::exists(path)) {
      ++skipped;
      progress.advance();
      continue;
    }
    if (!scene || scene->scene() != s) scene.emplace(layout, s, o);
    const io::FrameGraspness g = io::computeFrameGraspness(layout, *scene, f.camera, frame);
    io::writeGraspnessFile(path, g.values);  // atomic: an interrupted run leaves no truncated file
    constant += g.constant ? 1 : 0;
    ++written;
    progress.advance();
  }
  progress.finish();
  if (written > 0 && constant == written)
    Log::warn("every frame written was constant (no grasp with 0 < mu <= " +
              formatNumber(f.friction) + " anywhere): the files hold zeros");
  Log::info("wrote " + std::to_string(written) + " graspness files under " + f.root +
            "/graspness (" + std::to_string(skipped) + " kept, " + std::to_string(constant) +
            " constant frames written as zeros)");
}

}  // namespace

void addGraspnessVerb(CLI::App& root) {
  auto f = std::make_shared<GraspnessFlags>();
  CLI::App* verb = root.add_subcommand(
      "graspness",
      "Ground-truth point graspness of dataset frames (graspness/scene_XXXX/<camera>/NNNN.npy)");
  verb->add_option("DATASET_ROOT", f->root, "Dataset root in the GraspNet layout")->required();
  verb->add_option("--camera", f->camera, "kinect or realsense")->capture_default_str();
  verb->add_option("--scenes", f->scenes, "Scenes A:B (B excluded) or one id; default all");
  verb->add_option("--frames", f->frames, "Frames A:B (B excluded) or one id; default all");
  verb->add_option("--friction", f->friction,
                   "A grasp counts when 0 < mu <= this (the reference uses 0.8)")
      ->capture_default_str();
  verb->add_flag("--object-level", f->objectLevel,
                 "Ignore the scene collision labels (the paper's object-level variant)");
  verb->add_option("--measure", f->measure,
                   "feasible (ratio of feasible grasps), mean or max (score 1.1 - mu)")
      ->capture_default_str();
  verb->add_flag("--resume", f->resume, "Keep graspness files that already exist");
  verb->add_option("--shard", f->shard,
                   shardHelp("frames (scene by scene)", "") +
                       " Graspness files are per frame, so the shards together "
                       "write exactly the unsharded run's files; no merge is needed.");
  verb->callback([f] { runGraspness(*f); });
}

}  // namespace graspscope::app
