// graspscope: app/session/eval_flags.cpp — `eval`'s request for every caller: checks against the
// dataset, shard manifests, and the evaluation run (the CLI adds only its flags and printing).
#include "app/session/eval_flags.h"

#include <cstdio>
#include <filesystem>
#include <memory>

#include "app/session/request_parsing.h"
#include "engine/core/error.h"
#include "engine/core/log.h"
#include "io/dataset/eval_run.h"
#include "io/dataset/shard_manifest.h"
#include "io/formats/atomic_file.h"

namespace graspscope::app {
namespace fs = std::filesystem;

std::string shardHelp(const std::string& items, const std::string& merge) {
  return "Do only shard I/N of the work (0-based: 0/N .. N-1/N, Slurm's SLURM_ARRAY_TASK_ID of "
         "--array=0-(N-1)): the " +
         items +
         " in the unsharded order, cut into N contiguous blocks whose sizes differ by at most one; "
         "writes only this shard's files, atomically, and can be rerun" +
         (merge.empty() ? std::string(".") : "; then " + merge + " writes the shared files.");
}

std::optional<ShardSpec> EvalFlags::shardSpec() const {
  if (shard.empty()) return std::nullopt;
  return parseShard(shard);
}

std::map<std::string, std::string> EvalFlags::parameters(const io::EvalRequest& q) {
  std::string scenes;
  for (int s : q.scenes)
    scenes += (scenes.empty() ? "" : ",") + std::to_string(s);
  char width[32];
  std::snprintf(width, sizeof width, "%.17g", q.options.maxWidth);
  return {{"dataset", q.dataset},
          {"dump", q.dump},
          {"camera", q.camera},
          {"scenes", scenes},
          {"frames", std::to_string(q.firstFrame) + ":" + std::to_string(q.endFrame)},
          {"top", std::to_string(q.options.topK)},
          {"max_width", width},
          {"missing_as_empty", q.missingAsEmpty ? "yes" : "no"},
          {"verdicts", q.verdictDir.empty() ? "no" : "yes"}};
}

io::EvalRequest EvalFlags::request() const {
  io::EvalRequest q;
  q.dataset = dataset;
  q.dump = dump;
  q.camera = camera;
  requireCamera(camera);
  if (!io::GraspNetLayout::looksLikeDataset(dataset))
    throw Error(dataset, "is not a dataset root in the GraspNet layout (scenes/, models/)");
  const io::GraspNetLayout layout(dataset);
  q.scenes = parseSelection(scenes, layout.scenes(), "--scenes");
  if (!frames.empty()) {
    std::vector<int> all(static_cast<std::size_t>(layout.frameCount(q.scenes.front(), camera)));
    for (std::size_t i = 0; i < all.size(); ++i)
      all[i] = static_cast<int>(i);
    const std::vector<int> picked = parseSelection(frames, all, "--frames");
    q.firstFrame = picked.front();
    q.endFrame = picked.back() + 1;
  }
  if (top < 1 || top > 1000) throw Error("--top must be between 1 and 1000");
  q.options.topK = static_cast<std::size_t>(top);
  if (!(maxWidth > 0)) throw Error("--max-width must be positive");
  q.options.maxWidth = maxWidth;
  q.missingAsEmpty = missingAsEmpty;
  q.memoryDump = memoryDump;
  if (const auto s = shardSpec()) q.shard = *s;
  return q;
}

void printRun(const io::EvalRun& run) {
  std::printf("%-22s %8s %8s %8s\n", "", "AP", "AP0.8", "AP0.4");
  for (const auto& s : run.scenes)
    std::printf("scene %-16d %8.2f %8.2f %8.2f  (%zu frames)\n", s.scene, 100 * s.ap, 100 * s.ap08,
                100 * s.ap04, s.frames.size());
  for (const auto& s : run.splits)
    std::printf("%-22s %8.2f %8.2f %8.2f  (%zu scenes)\n", s.name.c_str(), 100 * s.ap, 100 * s.ap08,
                100 * s.ap04, s.scenes.size());
  std::printf("%-22s %8.2f %8.2f %8.2f\n", "all", 100 * run.ap, 100 * run.ap08, 100 * run.ap04);
}

io::ShardManifest startEvalShard(const io::EvalRequest& q, const std::string& manifestDir,
                                 const std::string& verb,
                                 const std::map<std::string, std::string>& extra) {
  io::ShardManifest m;
  m.verb = verb;
  m.shard = q.shard;
  m.parameters = EvalFlags::parameters(q);
  for (const auto& [key, value] : extra)
    m.parameters[key] = value;
  const std::vector<io::EvalItem> all = io::evalFrames(q);
  m.itemsTotal = all.size();
  m.items = q.shard.pick(all);
  // A rerun first withdraws the shard's old manifest: should it fail half-way, merge must see
  // the shard as unfinished rather than combine old scores with new verdict files.
  std::error_code ec;
  fs::remove(io::shardManifestPath(manifestDir, q.shard), ec);
  return m;
}

std::string evalShardDir(const std::string& results) {
  const fs::path out(results);
  return (out.parent_path() / (out.stem().string() + "_shards")).string();
}

io::EvalRun runEvaluation(const EvalFlags& flags, const std::string& output, bool noVerdicts,
                          const io::FrameCallback& onFrame) {
  io::EvalRequest q = flags.request();
  if (output.empty()) {
    if (flags.shardSpec())
      throw Error("--shard needs an output: the shard's manifest goes beside the results file");
    return io::evaluateDump(q, onFrame);
  }
  const fs::path out(output);
  if (out.extension() != ".json") throw Error(output, "the results file must end in .json");
  checkOutputPath(output, {q.dump}, ".json");
  io::refuseNonRegularTarget(output);
  // Named after the results file, so that two evaluations into one folder never share (and
  // overwrite) each other's verdicts: DIR/name.json → DIR/name_verdicts/.
  if (!noVerdicts)
    q.verdictDir = (out.parent_path() / (out.stem().string() + "_verdicts")).string();
  if (!out.parent_path().empty()) fs::create_directories(out.parent_path());
  if (flags.shardSpec()) {
    // Only this shard's verdicts and its manifest; results.json is merge's to write.
    const std::string dir = evalShardDir(output);
    io::ShardManifest m = startEvalShard(q, dir, "eval", {});
    m.run = io::evaluateDump(q, onFrame);
    io::writeShardManifest(dir, m);
    Log::info("shard " + q.shard.text() + ": " + std::to_string(m.items.size()) + " of " +
              std::to_string(m.itemsTotal) + " frames evaluated; wrote " +
              io::shardManifestPath(dir, q.shard) +
              "; when every shard is done, run graspscope merge " + output);
    return m.run;
  }
  const io::EvalRun run = io::evaluateDump(q, onFrame);
  io::writeEvalResults(output, run);
  return run;
}

}  // namespace graspscope::app
