// graspscope: io/dataset/eval_run.h — a whole evaluation run over a dump: scenes, frames in
// parallel, verdict files, and the summary.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "engine/core/shard.h"
#include "engine/eval/grasp_evaluation.h"
#include "io/dataset/eval_results.h"

namespace graspscope::io {

struct EvalRequest {
  std::string dataset, dump, camera = "kinect";
  std::vector<int> scenes;            ///< empty: every scene of the dataset
  int firstFrame = 0, endFrame = -1;  ///< [first, end); −1: every frame of each scene
  EvalOptions options;
  bool missingAsEmpty =
      false;               ///< score a missing dump file zero (with a warning) instead of failing
  std::string verdictDir;  ///< write verdicts/scene_XXXX/<camera>/NNNN.npy here (empty: none)
  ShardSpec shard;         ///< evaluate only this shard's block of evalFrames() (default: all)
  /// The dump held in memory (Python's {(scene, frame): grasps}), used instead of `dump`'s
  /// files; a frame it lacks is a missing frame.
  std::shared_ptr<const std::map<std::pair<int, int>, GraspGroup>> memoryDump;
};

/// A frame of an evaluation: (scene, frame).
using EvalItem = std::pair<int, int>;

/// Every frame an unsharded run of `request` evaluates, in its order (scenes as requested,
/// frames ascending): the work items `request.shard` splits. Throws graspscope::Error for a
/// scene with no frame in the range asked for.
std::vector<EvalItem> evalFrames(const EvalRequest& request);

/// Called once per frame (in any order, one call at a time) with what was evaluated.
using FrameCallback =
    std::function<void(int scene, int frame, const GraspGroup& dump, const FrameEvaluation&)>;

/// Evaluates every requested frame of the request's shard with a progress bar; frames run in
/// parallel. The run holds only the shard's scenes and frames (its means are the shard's). Throws
/// graspscope::Error naming the file at fault (a malformed or missing dump, a missing model).
EvalRun evaluateDump(const EvalRequest& request, const FrameCallback& onFrame = {});

/// Where the verdicts of a frame go under a verdict folder.
std::string verdictPath(const std::string& verdictDir, int scene, const std::string& camera,
                        int frame);

}  // namespace graspscope::io
