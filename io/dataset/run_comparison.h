// graspscope: io/dataset/run_comparison.h — two evaluations of one dataset compared: ΔAP per
// frame, scene and split, split by cause (the difference of the two decompositions), and the
// scene-level statistics of ../shared/docs/ap-decomposition.md. `graspscope compare` prints
// and writes it; Python's compare() returns it.
#pragma once

#include <string>
#include <vector>

#include "engine/eval/paired_statistics.h"
#include "io/dataset/eval_results.h"
#include "io/dataset/grasp_transitions.h"

namespace graspscope::io {

/// One frame, scene or split of both runs. AP as fractions (×1); delta = B − A.
struct ComparedScore {
  int scene = -1, frame = -1;  ///< −1 where the level has none
  int model = -1;              ///< an object's model id (objects only)
  std::string name;            ///< a split's
  double apA = 0, apB = 0, delta = 0;
  /// ΔAP by cause, averaged over the frictions as AP is: earned is delta itself; each cause's
  /// entry is B's loss minus A's (positive: B lost more to it), so delta = −Σ lost deltas.
  std::array<double, kLossCauseCount> deltaLost{};
};

struct RunComparison {
  std::string dataset, camera, dumpA, dumpB;
  std::size_t topK = 50;
  std::vector<ComparedScore> frames, scenes, splits;
  /// Per object (model id): the AP its grasps earned in each run (the run's object share,
  /// mean over μ), a model present in one run only counting 0 in the other.
  std::vector<ComparedScore> objects;
  ComparedScore overall;
  PairedStatistics statistics;  ///< over the scenes' deltas
  RunTransitions grasps;        ///< grasp by grasp (compareGrasps; unavailable until filled)
};

/// The frames with the largest |ΔAP|, at most `count`, largest first (ties: scene, frame).
std::vector<ComparedScore> largestChanges(const std::vector<ComparedScore>& scores,
                                          std::size_t count);

/// Compares `a` and `b`. Throws graspscope::Error naming `nameA`/`nameB` and the difference when
/// they cannot be compared: another dataset, camera, top-K, set of frames, or a results file
/// without the decomposition (written before it: evaluate again).
RunComparison compareRuns(const EvalRun& a, const EvalRun& b, const std::string& nameA,
                          const std::string& nameB, std::size_t resamples = 10000,
                          std::uint64_t seed = 0);

/// The comparison as JSON (AP and deltas ×100, as results files give AP):
/// {"format": "graspscope-compare", "a": {...}, "b": {...}, "frames": [{"scene", "frame",
///  "ap_a", "ap_b", "delta", "delta_by_cause": {"collision", ...}}], "scenes": [...],
///  "splits": [...], "overall": {..., "bootstrap_ci95": [lo, hi], "resamples", "seed",
///  "sign_test_p", "scenes_better", "scenes_worse", "scenes_tied"}}
std::string runComparisonJson(const RunComparison& c);

}  // namespace graspscope::io
