// graspscope: app/cli/merge_verb.cpp — `graspscope merge TARGET`: combines the shards of a batch
// job (`--shard I/N`) into exactly what the unsharded run writes.
//
// TARGET is what the shards were given: `eval -o DIR/NAME.json` → NAME.json (manifests in
// DIR/NAME_shards/), `report -o DIR` or `synth --out DIR` → DIR (manifests in DIR/shards/).
// Every check comes before the first write, so a refused merge leaves every file as it was.
#include <filesystem>
#include <memory>

#include "app/cli/cli_support.h"
#include "app/cli/verbs.h"
#include "app/session/eval_flags.h"
#include "app/session/shard_merge.h"
#include "engine/core/error.h"
#include "engine/core/log.h"
#include "engine/scene/picture_settings.h"
#include "io/dataset/report_page.h"
#include "io/dataset/shard_manifest.h"
#include "io/formats/atomic_file.h"

namespace graspscope::app {
using io::ReportFrame;
using io::reportFrameName;
using io::reportHtml;
using io::ReportPictures;
namespace {
namespace fs = std::filesystem;

// Each shard wrote its per-frame files before its manifest; a file missing now was removed
// since (or the shards wrote elsewhere): merging would give a report with holes.
void requirePerFrameFiles(const io::EvalRun& run, const std::string& verdictDir,
                          const std::string& pictureDir) {
  for (const io::SceneScore& s : run.scenes)
    for (const io::FrameScore& f : s.frames) {
      std::vector<std::string> files;
      if (!verdictDir.empty())
        files.push_back(io::verdictPath(verdictDir, s.scene, run.camera, f.frame));
      if (!pictureDir.empty())
        files.push_back(
            (fs::path(pictureDir) / reportFrameName(s.scene, run.camera, f.frame)).string());
      for (const std::string& file : files)
        if (!fs::exists(file))
          throw Error(file, "is missing although its shard finished: rerun that shard");
    }
}

void mergeEval(const std::string& results) {
  const std::vector<io::ShardManifest> set = io::readCompleteShardSet(evalShardDir(results));
  if (set.front().verb != "eval")
    throw Error(results, "the shards beside it are " + set.front().verb + " shards, not eval");
  io::refuseNonRegularTarget(results);
  const io::EvalRun run = io::mergeEvalShards(set);
  const fs::path out(results);
  const bool verdicts = set.front().parameters.at("verdicts") == "yes";
  requirePerFrameFiles(
      run, verdicts ? (out.parent_path() / (out.stem().string() + "_verdicts")).string() : "", "");
  io::writeEvalResults(results, run);
  printRun(run);
  Log::info("merged " + std::to_string(set.size()) + " eval shards into " + results);
}

void mergeReport(const std::vector<io::ShardManifest>& set, const fs::path& dir) {
  const io::EvalRun run = io::mergeEvalShards(set);
  requirePerFrameFiles(run, (dir / "verdicts").string(), dir.string());
  const std::string results = (dir / "results.json").string(), page = (dir / "index.html").string();
  io::refuseNonRegularTarget(results);
  io::refuseNonRegularTarget(page);
  std::vector<ReportFrame> frames;
  for (const io::SceneScore& s : run.scenes)
    for (const io::FrameScore& f : s.frames)
      frames.push_back({s.scene, f, reportFrameName(s.scene, run.camera, f.frame), {}, {}});
  io::attachWorstLostPositions(frames, (dir / "verdicts").string(), run.camera, run.topK, 5,
                               dir.string());
  io::writeEvalResults(results, run);
  printRun(run);
  // The shards drew their pictures with these parameters (startEvalShard records them).
  const auto parameter = [&](const char* key, const char* fallback) {
    const auto it = set.front().parameters.find(key);
    return it == set.front().parameters.end() ? std::string(fallback) : it->second;
  };
  ReportPictures pictures;
  pictures.color = parameter("color", "graspness");
  pictures.colormap =
      pictures.color == "graspness" ? "viridis" : defaultColormapFor(pictures.color);
  pictures.show = parameter("show", "evaluated");
  pictures.viewer = parameter("viewer", io::kDefaultViewerUrl);
  if (pictures.viewer == "none") pictures.viewer.clear();
  pictures.verdicts = "verdicts";
  io::writeFileAtomic(page, reportHtml(run, frames, "results.json", pictures));
  Log::info("merged " + std::to_string(set.size()) + " report shards into " + page + " (" +
            std::to_string(frames.size()) + " frames) and " + results);
}

void runMerge(const std::string& target) {
  std::error_code ec;
  if (fs::path(target).extension() == ".json" && !fs::is_directory(target, ec)) {
    mergeEval(target);
    return;
  }
  if (!fs::is_directory(target, ec))
    throw Error(target,
                "is neither an eval results file (NAME.json, beside NAME_shards/) nor a "
                "report or synth folder (with shards/)");
  const fs::path dir(target);
  const std::vector<io::ShardManifest> set = io::readCompleteShardSet((dir / "shards").string());
  const std::string& verb = set.front().verb;
  if (verb == "report")
    mergeReport(set, dir);
  else if (verb == "synth")
    mergeSynthShards(set, target);
  else
    throw Error(target, "holds shards of '" + verb + "', which merge does not combine here" +
                            (verb == "eval" ? " (merge the results file NAME.json)" : ""));
}

}  // namespace

void addMergeVerb(CLI::App& root) {
  auto target = std::make_shared<std::string>();
  CLI::App* verb = root.add_subcommand(
      "merge",
      "Combine the shards of a batch job (--shard I/N) into exactly what the unsharded run writes: "
      "eval's results.json and accuracy .npy, report's results.json and index.html, synth's "
      "splits.json. Refuses (exit 1, nothing written) a set with a missing shard, shards of "
      "different sizes or parameters, or overlapping items");
  verb->add_option("TARGET", *target,
                   "What the shards wrote to: eval's -o NAME.json, report's -o folder or synth's "
                   "--out folder")
      ->required();
  verb->callback([target] { runMerge(*target); });
}

}  // namespace graspscope::app
