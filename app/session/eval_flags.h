// graspscope: app/session/eval_flags.h — the flags `eval` and `report` share.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>

#include "io/dataset/eval_run.h"
#include "io/dataset/shard_manifest.h"

namespace CLI {
class App;  // add() is defined in app/cli/
}

namespace graspscope::app {

struct EvalFlags {
  std::string dataset, dump, camera = "kinect", scenes, frames, shard;
  int top = 50;
  double maxWidth = 0.1;
  bool missingAsEmpty = false;
  /// Grasps held in memory instead of `dump`'s files (Python's {(scene, frame): grasps}).
  std::shared_ptr<const std::map<std::pair<int, int>, GraspGroup>> memoryDump;

  void add(CLI::App& verb);
  /// Checks the flags against the dataset; throws graspscope::Error.
  io::EvalRequest request() const;
  /// --shard I/N, when given.
  std::optional<ShardSpec> shardSpec() const;
  /// What a shard manifest records of `q`, so that `merge` refuses shards of different jobs.
  static std::map<std::string, std::string> parameters(const io::EvalRequest& q);
};

/// The help text of --shard for a verb whose work items are `items`.
std::string shardHelp(const std::string& items, const std::string& merge);

/// The manifest a shard of `verb` (eval or report) will write into `manifestDir`, with the
/// request's parameters and `extra` ones; removes the shard's old manifest, so that a rerun
/// that fails leaves the shard unfinished rather than half old, half new.
io::ShardManifest startEvalShard(const io::EvalRequest& q, const std::string& manifestDir,
                                 const std::string& verb,
                                 const std::map<std::string, std::string>& extra);
/// Where the shards of `eval -o DIR/NAME.json` keep their manifests: DIR/NAME_shards/.
std::string evalShardDir(const std::string& results);
/// `graspscope eval` without its printing: checks the flags, evaluates, and when `output` is
/// set writes the results JSON, NAME_accuracy.npy and (unless noVerdicts) NAME_verdicts/
/// beside it. `onFrame` sees every frame's verdicts. With --shard (which needs `output`) it
/// evaluates only the shard's frames, writes their verdicts and the shard's manifest into
/// NAME_shards/ (results.json and the .npy are merge's to write) and returns the shard's run.
/// Throws graspscope::Error.
io::EvalRun runEvaluation(const EvalFlags& flags, const std::string& output, bool noVerdicts,
                          const io::FrameCallback& onFrame = {});

/// The AP table of a run on stdout.
void printRun(const io::EvalRun& run);

}  // namespace graspscope::app
