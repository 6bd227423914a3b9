// graspscope: app/cli/synth_verb.cpp — `graspscope synth`: a synthetic dataset in the
// GraspNet-1Billion layout.
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>

#include "app/cli/cli_support.h"
#include "app/cli/verbs.h"
#include "app/session/eval_flags.h"
#include "app/session/shard_merge.h"
#include "engine/core/error.h"
#include "engine/core/log.h"
#include "io/dataset/shard_manifest.h"
#include "io/dataset/synthetic_dataset.h"

namespace graspscope::app {
namespace {

struct SynthFlags {
  io::SynthOptions options;
  std::string objects = "5:8", camera = "both", shard;
  bool noLabels = false;
};

// Every option that changes a byte of the dataset, as text: a shard manifest records them, and
// merge rebuilds the options of the unsharded run from them.
std::map<std::string, std::string> synthParameters(const io::SynthOptions& o) {
  std::string cameras;
  for (const std::string& c : o.cameras)
    cameras += (cameras.empty() ? "" : ",") + c;
  char spacing[32];
  std::snprintf(spacing, sizeof spacing, "%.9g", double(o.labelSpacing));
  return {{"scenes", std::to_string(o.scenes)},
          {"frames", std::to_string(o.frames)},
          {"objects", std::to_string(o.minObjects) + ":" + std::to_string(o.maxObjects)},
          {"seed", std::to_string(o.seed)},
          {"cameras", cameras},
          {"models", std::to_string(o.libraryModels)},
          {"label_spacing", spacing},
          {"sdf_dim", std::to_string(o.sdf.dim)},
          {"noise", o.depthNoise ? "yes" : "no"},
          {"labels", o.labelsWanted ? "yes" : "no"}};
}

io::SynthOptions synthOptionsFrom(const std::map<std::string, std::string>& p,
                                  const std::string& root) {
  const auto get = [&](const char* key) {
    const auto it = p.find(key);
    if (it == p.end()) throw Error(root, std::string("synth shard manifests lack ") + key);
    return it->second;
  };
  io::SynthOptions o;
  o.out = root;
  try {
    o.scenes = std::stoi(get("scenes"));
    o.frames = std::stoi(get("frames"));
    const std::string objects = get("objects");
    o.minObjects = std::stoi(objects.substr(0, objects.find(':')));
    o.maxObjects = std::stoi(objects.substr(objects.find(':') + 1));
    o.seed = std::stoull(get("seed"));
    o.libraryModels = std::stoi(get("models"));
    o.labelSpacing = std::stof(get("label_spacing"));
    o.sdf.dim = std::stoi(get("sdf_dim"));
  } catch (const std::exception&) {
    throw Error(root, "synth shard manifests hold a parameter that is not a number");
  }
  o.cameras.clear();
  const std::string cameras = get("cameras");
  for (std::size_t at = 0; at <= cameras.size();) {
    const std::size_t comma = std::min(cameras.find(',', at), cameras.size());
    o.cameras.push_back(cameras.substr(at, comma - at));
    at = comma + 1;
  }
  o.depthNoise = get("noise") == "yes";
  o.labelsWanted = get("labels") == "yes";
  return o;
}

void runSynth(SynthFlags f) {
  io::SynthOptions& o = f.options;
  const auto colon = f.objects.find(':');
  try {
    o.minObjects = std::stoi(f.objects.substr(0, colon));
    o.maxObjects =
        colon == std::string::npos ? o.minObjects : std::stoi(f.objects.substr(colon + 1));
  } catch (const std::exception&) {
    throw Error("--objects expects MIN:MAX, got '" + f.objects + "'");
  }
  if (f.camera == "both") {
    o.cameras = {"kinect", "realsense"};
  } else if (f.camera == "kinect" || f.camera == "realsense") {
    o.cameras = {f.camera};
  } else {
    throw Error("--camera must be kinect, realsense or both");
  }
  if (!(o.labelSpacing > 0.002f)) throw Error("--label-spacing must be more than 0.002 m");
  if (o.sdf.dim < 2 * o.sdf.padding + 3 || o.sdf.dim > 1000)
    throw Error("--sdf-dim must be in " + std::to_string(2 * o.sdf.padding + 3) + "..1000");
  o.labelsWanted = !f.noLabels;
  std::error_code ec;
  if (std::filesystem::exists(o.out, ec) && !std::filesystem::is_directory(o.out, ec))
    throw Error(o.out, "is a file; --out names the dataset folder to create or complete");
  if (!f.shard.empty()) o.shard = parseShard(f.shard);
  io::ShardManifest m;
  const std::string shards = (std::filesystem::path(o.out) / "shards").string();
  if (o.shard) {
    m.verb = "synth";
    m.shard = *o.shard;
    m.parameters = synthParameters(o);
    std::vector<int> all(static_cast<std::size_t>(std::max(o.scenes, 0)));
    for (std::size_t i = 0; i < all.size(); ++i)
      all[i] = static_cast<int>(i);
    m.itemsTotal = all.size();
    for (int scene : m.shard.pick(all))
      m.items.emplace_back(scene, -1);
    std::error_code gone;  // a failing rerun must leave the shard unfinished
    std::filesystem::remove(io::shardManifestPath(shards, m.shard), gone);
  }
  const io::SynthSummary s = io::generateSyntheticDataset(o);
  if (o.shard) {
    io::writeShardManifest(shards, m);
    Log::info("shard " + m.shard.text() + ": scenes " +
              (m.items.empty() ? std::string("none")
                               : std::to_string(m.items.front().first) + ".." +
                                     std::to_string(m.items.back().first)) +
              "; when every shard is done, graspscope merge " + o.out +
              " writes splits.json and the models no scene uses");
  }
  Log::info("dataset " + o.out + ": " + std::to_string(s.framesWritten) + " frames written (" +
            std::to_string(s.framesSkipped) + " already there), " +
            std::to_string(s.labelsWritten) + " grasp label files (" +
            std::to_string(s.labelsSkipped) + " already there), " +
            std::to_string(s.collisionLabelsWritten) + " scene collision label files, " +
            std::to_string(s.modelsWritten) + " models, " + std::to_string(s.sdfsWritten) +
            " model SDFs");
}

}  // namespace

void mergeSynthShards(const std::vector<io::ShardManifest>& set, const std::string& root) {
  io::SynthOptions o = synthOptionsFrom(set.front().parameters, root);
  // The unsharded run over a dataset whose scenes are all there: it keeps every frame and label
  // (each is checked present and skipped) and writes only what no shard writes.
  const io::SynthSummary s = io::generateSyntheticDataset(o);
  if (s.framesWritten > 0 || s.collisionLabelsWritten > 0)
    Log::warn(root + ": merge had to write " + std::to_string(s.framesWritten) + " frames and " +
              std::to_string(s.collisionLabelsWritten) +
              " collision label files that a shard should have (files removed after it ran?)");
  Log::info("merged " + std::to_string(set.size()) + " synth shards into " + root + ": " +
            std::to_string(s.modelsWritten) + " unused models and splits.json written");
}

void addSynthVerb(CLI::App& root) {
  auto f = std::make_shared<SynthFlags>();
  CLI::App* verb = root.add_subcommand("synth",
                                       "Generate synthetic scenes in the GraspNet-1Billion layout, "
                                       "labelled by the look-ahead search");
  verb->add_option("--out", f->options.out, "Dataset root to create or complete")->required();
  verb->add_option("--scenes", f->options.scenes, "Number of scenes")
      ->capture_default_str()
      ->check(positiveInteger());
  verb->add_option("--frames", f->options.frames, "Frames per camera and scene (1-256)")
      ->capture_default_str()
      ->check(numberCheck(
          "an integer in 1..256", [](double v) { return v >= 1 && v <= 256; }, true));
  verb->add_option("--objects", f->objects, "Objects per scene MIN:MAX")->capture_default_str();
  verb->add_option("--seed", f->options.seed,
                   "Seed: the same seed gives the same dataset, byte for byte")
      ->capture_default_str()
      ->check(nonNegativeInteger());
  verb->add_option("--camera", f->camera, "kinect, realsense or both")->capture_default_str();
  verb->add_option("--models", f->options.libraryModels,
                   "Size of the object library (models/000...)")
      ->capture_default_str()
      ->check(positiveInteger());
  verb->add_option("--label-spacing", f->options.labelSpacing,
                   "Spacing of the label points on each model (m)")
      ->capture_default_str()
      ->check(positiveNumber());
  verb->add_option("--sdf-dim", f->options.sdf.dim,
                   "Samples along each model's longest axis in models/NNN/textured.sdf (the "
                   "grid that grades the labels and that the evaluator reads)")
      ->capture_default_str();
  verb->add_flag("--noise", f->options.depthNoise,
                 "Add depth noise and grazing-angle dropouts like a real sensor");
  verb->add_flag("--no-labels", f->noLabels,
                 "Only models and frames: skip grasp and collision labels");
  verb->add_option("--shard", f->shard,
                   shardHelp("scenes (with the models and grasp labels they use; scenes, not "
                             "frames, because a scene's frames share its collision labels)",
                             "graspscope merge DIR"));
  verb->callback([f] { runSynth(*f); });
}

}  // namespace graspscope::app
