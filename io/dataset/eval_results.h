// graspscope: io/dataset/eval_results.h — what `graspscope eval` writes: the AP tables as JSON, the
// (scenes, frames, K, 6) accuracy array as .npy, and one verdict .npy per frame.
//
// Verdict files, verdicts/scene_XXXX/<camera>/NNNN.npy: float64 (N, 24), one row per row of the
// dump in its order; the columns are verdictColumns():
//   stage (0 evaluated, 1 removed by NMS, 2 by the per-object cap, 3 by the top-K cut),
//   outcome (0 force closure, 1 collision, 2 empty, 3 no contact, 4 no force closure,
//   5 not evaluated), score (graspnetAPI's μ, or −1), rank (among the evaluated, by predicted
//   score; −1), object (index in the frame's annotation), model_id, object_distance (m),
//   width_clipped (−1, 0, +1), left, right, bottom, inner (points in each gripper region),
//   table, own_object, other_objects (colliding points by source), contacts (0–2),
//   angle1, angle2 (friction-cone angles, rad), fc_0.2 … fc_1.2 (1 closes, 0 not, −1 untested),
//   contact_model (0 none, 1 mesh rays, 2 dex-net SDF), contact1_xyz, normal1_xyz,
//   contact2_xyz, normal2_xyz (camera frame, m; NaN for a jaw without contact). Files of 24
//   columns (before the contact columns) still read.
#pragma once

#include <array>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "engine/eval/ap_decomposition.h"
#include "engine/eval/grasp_evaluation.h"

namespace graspscope::io {

/// A frame's scores without its verdicts.
struct FrameScore {
  int frame = 0;
  double ap = 0, ap08 = 0, ap04 = 0;
  std::size_t input = 0, afterNms = 0, afterCap = 0, evaluated = 0;
  std::array<std::size_t, 6> outcomes{};  ///< evaluated grasps per EvalOutcome (0–4 used)
  std::vector<std::array<double, 6>> accuracy;
  std::string warning;
  // Where the AP went (engine/eval/ap_decomposition.h) and how the grasps thinned out.
  ApShare shares;
  std::map<int, ApShare> objectShares;  ///< by model id
  std::size_t widthClipped = 0;         ///< grasps whose width was raised to 0 or cut to 0.1 m
  std::size_t farFromObjects = 0;       ///< NMS survivors > kFarFromObjects from every object
};

/// The distance from every object beyond which a surviving grasp counts as "far" in the
/// attrition counts (informational: GraspNet assigns it to the nearest object anyway).
inline constexpr double kFarFromObjects = 0.02;

struct SceneScore {
  int scene = 0;
  double ap = 0, ap08 = 0, ap04 = 0;
  std::vector<FrameScore> frames;
  std::map<int, std::string> contactModels;  ///< model id → contact model used
  ApShare shares;                            ///< the mean of its frames'
  std::map<int, ApShare> objectShares;       ///< the mean over its frames (0 where absent)
};

struct SplitScore {
  std::string name;
  std::vector<int> scenes;
  double ap = 0, ap08 = 0, ap04 = 0;
  ApShare shares;  ///< the mean of its scenes'
};

/// A whole run, as graspnetAPI would report it (×1 here; the JSON also has ×100).
struct EvalRun {
  std::string dataset, dump, camera;
  std::size_t topK = 50;
  std::vector<SceneScore> scenes;
  std::vector<SplitScore> splits;
  double ap = 0, ap08 = 0, ap04 = 0;
  ApShare shares;                       ///< the mean of the scenes', as AP is
  std::map<int, ApShare> objectShares;  ///< the mean of the scenes' object shares
  bool decomposed = true;  ///< false for a results file written before the decomposition
};

/// FrameScore from a frame's evaluation.
FrameScore frameScore(int frame, const FrameEvaluation& e);
/// Scene means over frames, then split means over scenes and the overall mean (of scenes).
void summariseRun(EvalRun& run, const std::vector<SplitScore>& splits);

/// The results JSON text writeEvalResults writes (AP ×100, per scene, frame and split).
std::string evalResultsJson(const EvalRun& run);
/// graspnetAPI's res array (scenes, frames, K, 6), frames padded with zeros; `shape` gets its
/// four dimensions.
std::vector<double> evalAccuracyArray(const EvalRun& run, std::array<std::size_t, 4>& shape);

/// results.json, and beside it <stem>_accuracy.npy, both atomically.
void writeEvalResults(const std::string& path, const EvalRun& run);
EvalRun readEvalResults(const std::string& path);
/// The same from the JSON text of a results file (`source` names it in errors).
/// Frames are converted as they are parsed, so a full-benchmark file (23,040 frames, ~460 MB)
/// never exists whole as a JSON DOM.
EvalRun parseEvalResults(std::string_view text, const std::string& source);

const std::vector<std::string>& verdictColumns();
/// The rows of a verdict file, (N, verdictColumns().size()) row-major float64.
std::vector<double> verdictRows(const std::vector<GraspEvalVerdict>& verdicts);
void writeVerdicts(const std::string& path, const std::vector<GraspEvalVerdict>& verdicts);
/// Reads a verdict file; throws graspscope::Error naming it for a wrong shape.
std::vector<GraspEvalVerdict> readVerdicts(const std::string& path);

/// The splits of a dataset: its splits.json ({"name": [scene ids]}) when there is one, else
/// GraspNet-1Billion's (train 0–99, test_seen 100–129, test_similar 130–159, test_novel
/// 160–189). Only splits holding an evaluated scene are returned.
std::vector<SplitScore> datasetSplits(const std::string& root, const std::vector<int>& scenes);

}  // namespace graspscope::io
