// graspscope: app/synth_verb.cpp — `graspscope synth`: a synthetic dataset in the
// GraspNet-1Billion layout.
#include <filesystem>
#include <memory>

#include "app/cli_support.h"
#include "app/verbs.h"
#include "engine/core/error.h"
#include "engine/core/log.h"
#include "io/synthetic_dataset.h"

namespace graspscope::app {
namespace {

struct SynthFlags {
  io::SynthOptions options;
  std::string objects = "5:8", camera = "both";
  bool noLabels = false;
};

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
  const io::SynthSummary s = io::generateSyntheticDataset(o);
  Log::info("dataset " + o.out + ": " + std::to_string(s.framesWritten) + " frames written (" +
            std::to_string(s.framesSkipped) + " already there), " +
            std::to_string(s.labelsWritten) + " grasp label files (" +
            std::to_string(s.labelsSkipped) + " already there), " +
            std::to_string(s.collisionLabelsWritten) + " scene collision label files, " +
            std::to_string(s.modelsWritten) + " models, " + std::to_string(s.sdfsWritten) +
            " model SDFs");
}

}  // namespace

void addSynthVerb(CLI::App& root) {
  auto f = std::make_shared<SynthFlags>();
  CLI::App* verb = root.add_subcommand("synth",
                                       "Generate synthetic scenes in the GraspNet-1Billion layout, "
                                       "labelled by the look-ahead search");
  verb->add_option("--out", f->options.out, "Dataset root to create or complete")->required();
  verb->add_option("--scenes", f->options.scenes, "Number of scenes")->capture_default_str();
  verb->add_option("--frames", f->options.frames, "Frames per camera and scene (1-256)")
      ->capture_default_str();
  verb->add_option("--objects", f->objects, "Objects per scene MIN:MAX")->capture_default_str();
  verb->add_option("--seed", f->options.seed,
                   "Seed: the same seed gives the same dataset, byte for byte")
      ->capture_default_str();
  verb->add_option("--camera", f->camera, "kinect, realsense or both")->capture_default_str();
  verb->add_option("--models", f->options.libraryModels,
                   "Size of the object library (models/000...)")
      ->capture_default_str();
  verb->add_option("--label-spacing", f->options.labelSpacing,
                   "Spacing of the label points on each model (m)")
      ->capture_default_str();
  verb->add_option("--sdf-dim", f->options.sdf.dim,
                   "Samples along each model's longest axis in models/NNN/textured.sdf (the "
                   "grid that grades the labels and that the evaluator reads)")
      ->capture_default_str();
  verb->add_flag("--noise", f->options.depthNoise,
                 "Add depth noise and grazing-angle dropouts like a real sensor");
  verb->add_flag("--no-labels", f->noLabels,
                 "Only models and frames: skip grasp and collision labels");
  verb->callback([f] { runSynth(*f); });
}

}  // namespace graspscope::app
