// graspscope: io/dataset/grasp_transitions.h — two eval runs compared grasp by grasp: each
// frame's ranked grasps read from the dumps and verdict files, matched across the runs
// (engine/eval/grasp_matching.h), and the transitions counted per frame and overall.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/eval/grasp_matching.h"
#include "io/dataset/eval_results.h"

namespace graspscope::io {

/// Where a results file's verdicts are: NAME_verdicts/ beside `eval -o NAME.json`, or
/// verdicts/ beside a report's results.json. Empty when neither exists.
std::string verdictDirOf(const std::string& resultsPath);

/// One run's per-frame files.
struct RunFiles {
  std::string results, dump, verdicts, camera;
};

/// The files of `run` read from `resultsPath`. `verdicts` is empty when the run has none.
RunFiles runFiles(const EvalRun& run, const std::string& resultsPath);

/// Both runs' ranked grasps of one frame and how they pair up.
struct FrameGraspMatch {
  std::vector<RankedGrasp> a, b;
  std::vector<GraspPair> pairs;
  GraspTransitions counts;
};

/// Reads both runs' dump and verdicts of (scene, frame) and matches their top-K grasps. Throws
/// graspscope::Error naming a file that is missing or does not belong to its dump.
FrameGraspMatch matchFrameGrasps(const RunFiles& a, const RunFiles& b, int scene, int frame,
                                 std::size_t topK);

struct FrameTransitions {
  int scene = 0, frame = 0;
  GraspTransitions counts;
};

/// Every frame's transitions and their sum, or why there are none.
struct RunTransitions {
  std::vector<FrameTransitions> frames;  ///< in the runs' frame order
  GraspTransitions overall;
  bool available = false;
  std::string missing;  ///< when not available: which run lacks its verdicts and why
};

/// Matches every frame of `a` (compareRuns has checked that the runs share their frames) in
/// parallel with a progress bar. A run without verdict files gives `available = false` with
/// the reason (the `eval` option that omitted them), not an error.
RunTransitions compareGrasps(const EvalRun& a, const RunFiles& filesA, const RunFiles& filesB);

/// "success->collision" style keys for JSON and tables: A's state, then B's; "new" and "gone"
/// for grasps of one run only.
std::string transitionKey(const char* from, const char* to);

}  // namespace graspscope::io
