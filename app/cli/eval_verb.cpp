// graspscope: app/cli/eval_verb.cpp — `graspscope eval`: GraspNet AP of a dump, with verdicts.
#include <cstdio>
#include <filesystem>
#include <memory>

#include "app/cli/cli_support.h"
#include "app/cli/verbs.h"
#include "app/session/eval_flags.h"
#include "engine/core/error.h"
#include "engine/core/log.h"
#include "io/dataset/eval_run.h"
#include "io/dataset/shard_manifest.h"
#include "io/formats/atomic_file.h"

namespace graspscope::app {
namespace fs = std::filesystem;

void EvalFlags::add(CLI::App& verb) {
  verb.add_option("DATASET_ROOT", dataset, "Dataset root in the GraspNet-1Billion layout")
      ->required();
  verb.add_option("--dump", dump,
                  "Predictions: DUMP/scene_XXXX/<camera>/NNNN.npy (GraspGroup N x 17)")
      ->required();
  verb.add_option("--camera", camera, "kinect or realsense")->capture_default_str();
  verb.add_option("--scenes", scenes, "Scenes A:B (B excluded) or one id; default all");
  verb.add_option("--frames", frames, "Frames A:B (B excluded) or one id; default all");
  verb.add_option("--top", top, "Grasps per frame that count (graspnetAPI's TOP_K)")
      ->capture_default_str();
  verb.add_option("--max-width", maxWidth, "Widths are clipped to [0, this] (m)")
      ->capture_default_str();
  verb.add_flag(
      "--missing-as-empty", missingAsEmpty,
      "Score a frame whose dump file is missing as zero (with a warning) instead of failing");
  verb.add_option(
      "--shard", shard,
      shardHelp("frames", "graspscope merge " +
                              std::string(verb.get_name() == "eval" ? "NAME.json" : "REPORT_DIR")));
}

namespace {

struct EvalOptions {
  EvalFlags eval;
  std::string output;
  bool noVerdicts = false;
};

void runEval(const EvalOptions& o) {
  const io::EvalRun run = runEvaluation(o.eval, o.output, o.noVerdicts);
  if (o.eval.shardSpec()) return;  // runEvaluation reported the shard's manifest
  printRun(run);
  const fs::path out(o.output);
  Log::info("wrote " + o.output +
            (o.noVerdicts
                 ? ""
                 : " and the verdicts under " +
                       (out.parent_path() / (out.stem().string() + "_verdicts")).string()));
}

}  // namespace

void addEvalVerb(CLI::App& root) {
  auto o = std::make_shared<EvalOptions>();
  CLI::App* verb = root.add_subcommand(
      "eval", "GraspNet-1Billion AP, AP0.8 and AP0.4 of a dump, with a verdict for every grasp");
  o->eval.add(*verb);
  verb->add_option(
          "-o,--output", o->output,
          "Results JSON NAME.json; beside it NAME_accuracy.npy (graspnetAPI's res array) and "
          "NAME_verdicts/scene_XXXX/<camera>/NNNN.npy (one verdict row per dump row)")
      ->required();
  verb->add_flag("--no-verdicts", o->noVerdicts, "Do not write the per-grasp verdict files");
  verb->callback([o] { runEval(*o); });
}

}  // namespace graspscope::app
