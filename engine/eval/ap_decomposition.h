// graspscope: engine/eval/ap_decomposition.h — where a frame's AP went. GraspNet's AP at a
// friction μ is a weighted sum over the K ranked positions (../shared/docs/ap-decomposition.md):
// AP_μ = Σ_i w_i·s_i with w_i = (1/K)·Σ_{k=i..K} 1/k and Σ w_i = 1. So it splits exactly into
// what the successful positions earned and what the others lost, each lost position charged to
// one cause, per frame, per object and per μ.
#pragma once

#include <array>
#include <cstddef>
#include <map>
#include <vector>

#include "engine/eval/grasp_evaluation.h"

namespace graspscope {

/// Why a ranked position earned nothing at a friction μ.
enum class LossCause : int {
  Collision = 0,       ///< the gripper hits the scene (the evaluator's model)
  Empty = 1,           ///< too few object points between the fingers
  NoContact = 2,       ///< a finger closes on nothing
  NoForceClosure = 3,  ///< contacts, but no force closure at this μ (it may close at a larger one)
  Unfilled = 4,        ///< fewer than K grasps were left to rank
};
inline constexpr std::size_t kLossCauseCount = 5;
/// "collision", "empty", "no_contact", "no_force_closure", "unfilled" (the results JSON keys).
const char* lossCauseName(LossCause cause);

/// The cause charged to a ranked position that fails at some μ, by its outcome (a success that
/// closes only above a μ lost that μ to force closure).
LossCause lossCauseOf(EvalOutcome outcome);

/// A share of AP per friction of kEvalFrictions: what was earned and what each cause lost, as
/// fractions of 1 (a frame's earned + Σ lost = 1 at every μ).
struct ApShare {
  std::array<double, 6> earned{};
  std::array<std::array<double, 6>, kLossCauseCount> lost{};

  /// this += scale · other, entry by entry.
  void add(const ApShare& other, double scale = 1);
  /// earned + Σ lost at friction `j` (1 for a frame, the share's weight for an object).
  double total(std::size_t j) const;
  friend bool operator==(const ApShare&, const ApShare&) = default;
};

/// w_1 … w_K of the ranked positions: w_i = (1/K)·Σ_{k=i..K} 1/k.
std::vector<double> rankWeights(std::size_t topK);

/// Where one frame's AP went: the frame's share, and each object's (by model id; the positions
/// whose grasp was assigned to it). Unfilled positions belong to no object, so the objects'
/// shares plus the frame's unfilled loss give the frame's share.
struct FrameApShares {
  ApShare frame;
  std::map<int, ApShare> objects;
};

/// The decomposition of an evaluated frame (K = e.accuracy.size()). The frame's earned share at
/// each μ is the mean of its accuracy column, graspnetAPI's AP_μ itself; the losses are the
/// weights of the positions that failed, by cause.
FrameApShares decomposeFrameAp(const FrameEvaluation& e);

/// A ranked grasp that lost AP: what a report lists first.
struct LostPosition {
  std::size_t row = 0;  ///< the grasp's row in the dump
  int rank = 0;         ///< 0-based position among the ranked grasps
  int modelId = -1;
  LossCause cause = LossCause::NoForceClosure;  ///< its outcome's cause
  double lost = 0;      ///< AP it lost, averaged over the frictions (w_rank · failed μ / 6)
  double closesAt = 0;  ///< the μ at which it is in force closure (> 0), or 0 for none
};

/// The ranked grasps of `verdicts` that lost AP, the largest loss first (ties: the better rank
/// first), at most `count` of them. K is `topK`.
std::vector<LostPosition> worstLostPositions(const std::vector<GraspEvalVerdict>& verdicts,
                                             std::size_t topK, std::size_t count);

}  // namespace graspscope
