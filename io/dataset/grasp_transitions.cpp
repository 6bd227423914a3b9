// graspscope: io/dataset/grasp_transitions.cpp
#include "io/dataset/grasp_transitions.h"

#include <filesystem>

#include "engine/core/error.h"
#include "engine/core/parallel.h"
#include "engine/core/progress.h"
#include "io/dataset/eval_dataset.h"
#include "io/dataset/eval_run.h"

namespace graspscope::io {
namespace fs = std::filesystem;

std::string verdictDirOf(const std::string& resultsPath) {
  const fs::path p(resultsPath);
  std::error_code ec;
  const fs::path beside = p.parent_path() / (p.stem().string() + "_verdicts");
  if (fs::is_directory(beside, ec)) return beside.string();
  const fs::path report = p.parent_path() / "verdicts";
  if (p.filename() == "results.json" && fs::is_directory(report, ec)) return report.string();
  return "";
}

RunFiles runFiles(const EvalRun& run, const std::string& resultsPath) {
  return {resultsPath, run.dump, verdictDirOf(resultsPath), run.camera};
}

std::string transitionKey(const char* from, const char* to) {
  return std::string(from) + "->" + to;
}

namespace {
std::vector<RankedGrasp> rankedOf(const RunFiles& f, int scene, int frame, std::size_t topK) {
  const std::string dump = dumpPath(f.dump, scene, f.camera, frame);
  const std::string verdicts = verdictPath(f.verdicts, scene, f.camera, frame);
  // A frame scored zero (--missing-as-empty, an empty dump) has no rows and ranks nothing.
  if (fs::exists(verdicts) && readVerdicts(verdicts).empty()) return {};
  if (!fs::exists(dump))
    throw Error(dump, "is missing: " + f.results +
                          " was evaluated from it (the grasps are "
                          "matched by their poses)");
  try {
    return rankedGrasps(readDump(dump), readVerdicts(verdicts), topK);
  } catch (const Error& e) {
    if (!e.path().empty()) throw;
    throw Error(verdicts, e.what());
  }
}
}  // namespace

FrameGraspMatch matchFrameGrasps(const RunFiles& a, const RunFiles& b, int scene, int frame,
                                 std::size_t topK) {
  FrameGraspMatch m;
  m.a = rankedOf(a, scene, frame, topK);
  m.b = rankedOf(b, scene, frame, topK);
  m.pairs = matchRankedGrasps(m.a, m.b);
  m.counts = countTransitions(m.a, m.b, m.pairs);
  return m;
}

RunTransitions compareGrasps(const EvalRun& a, const RunFiles& filesA, const RunFiles& filesB) {
  RunTransitions t;
  for (const RunFiles* f : {&filesA, &filesB})
    if (f->verdicts.empty()) {
      const fs::path p(f->results);
      t.missing = f->results + " has no verdict files (no " + p.stem().string() +
                  "_verdicts/ beside it: it was evaluated with --no-verdicts); evaluate it "
                  "without --no-verdicts to compare the runs grasp by grasp";
      return t;
    }
  for (const RunFiles* f : {&filesA, &filesB})
    if (f->dump.empty()) {
      t.missing = f->results +
                  " names no dump: it was evaluated from grasps held in memory (Python's "
                  "evaluate() with a dict), so there are no poses to match; evaluate a dump "
                  "folder to compare the runs grasp by grasp";
      return t;
    }
  for (const SceneScore& s : a.scenes)
    for (const FrameScore& f : s.frames)
      t.frames.push_back({s.scene, f.frame, {}});
  Progress progress("matching grasps", t.frames.size());
  std::vector<std::string> errors(t.frames.size());
  parallelFor(
      t.frames.size(),
      [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) {
          try {
            t.frames[i].counts =
                matchFrameGrasps(filesA, filesB, t.frames[i].scene, t.frames[i].frame, a.topK)
                    .counts;
          } catch (const std::exception& e) {  // parallelFor's bodies must not throw
            errors[i] = e.what();
          }
          progress.advance();
        }
      },
      8);
  progress.finish();
  for (const std::string& e : errors)
    if (!e.empty()) throw Error(e);
  for (const FrameTransitions& f : t.frames)
    t.overall.add(f.counts);
  t.available = true;
  return t;
}

}  // namespace graspscope::io
