// graspscope: engine/eval/grasp_matching.h — two runs' ranked grasps of one frame matched grasp by
// grasp, and what happened to each: kept its verdict, changed it (success → collision, no force
// closure → success, …), only in one run.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "engine/eval/grasp_evaluation.h"
#include "engine/grasp/grasp.h"
#include "engine/grasp/grasp_nms.h"

namespace graspscope {

/// What a ranked grasp ended as (its evaluated outcome).
enum class GraspState : int {
  Success = 0,
  Collision = 1,
  Empty = 2,
  NoContact = 3,
  NoForceClosure = 4
};
inline constexpr std::size_t kGraspStateCount = 5;
/// "success", "collision", "empty", "no_contact", "no_force_closure" (the JSON keys).
const char* graspStateName(GraspState state);

/// A grasp that holds one of a frame's top-K positions.
struct RankedGrasp {
  std::size_t row = 0;  ///< in the dump
  int rank = 0;         ///< 0-based position
  int modelId = -1;     ///< the object it was assigned to
  GraspState state = GraspState::NoForceClosure;
  double mu = -1;  ///< graspnetAPI's score: the smallest closing μ, or −1
  Grasp grasp;     ///< as read from the dump
};

/// The grasps of `dump` that hold a position of the top `topK`, by rank. `verdicts` are the
/// evaluation's of the same dump (one per row). Throws graspscope::Error when the counts differ.
std::vector<RankedGrasp> rankedGrasps(const GraspGroup& dump,
                                      const std::vector<GraspEvalVerdict>& verdicts,
                                      std::size_t topK);

/// A matched pair or a grasp of one run only: indices into the two ranked lists, −1 for none.
struct GraspPair {
  int a = -1, b = -1;
};

/// Matches A's ranked grasps with B's: the same object, translations closer than
/// `t.translation` and rotations closer than `t.rotation` (NMS's thresholds, 3 cm and 30°).
/// Greedy and one to one: A's grasps in rank order each take the nearest unmatched B grasp
/// (by translation; ties: B's better rank). Returns the matched pairs in A's rank order, then
/// A's unmatched ({a, −1}), then B's unmatched ({−1, b}) in B's rank order.
std::vector<GraspPair> matchRankedGrasps(const std::vector<RankedGrasp>& a,
                                         const std::vector<RankedGrasp>& b,
                                         const NmsThresholds& t = {});

/// What happened to a grasp of a pair, in one word (the colour ids of ColormapId::Transition).
enum class GraspChange : int { Kept = 1, Fixed = 2, Broken = 3, Failing = 4, Gone = 5, New = 6 };
/// "success in both", "fixed", "broken", "failing in both", "only in A", "only in B".
const char* graspChangeName(GraspChange change);
/// "kept", "fixed", "broken", "failing", "A only", "B only" (narrow tables).
const char* graspChangeShortName(GraspChange change);
/// The change of a pair (a and b index the ranked lists, −1 for none).
GraspChange graspChange(const std::vector<RankedGrasp>& a, const std::vector<RankedGrasp>& b,
                        const GraspPair& pair);

/// Counts of what happened to the grasps of a frame (or many frames, added up).
struct GraspTransitions {
  /// matched[s][t]: matched grasps that were state s in A and t in B.
  std::array<std::array<std::size_t, kGraspStateCount>, kGraspStateCount> matched{};
  std::array<std::size_t, kGraspStateCount> gone{};   ///< A's grasps without a match, by state
  std::array<std::size_t, kGraspStateCount> added{};  ///< B's grasps without a match, by state

  void add(const GraspTransitions& other);
  std::size_t matchedCount() const;
  /// Matched grasps whose state changed.
  std::size_t changedCount() const;
  std::size_t goneCount() const;
  std::size_t addedCount() const;
  friend bool operator==(const GraspTransitions&, const GraspTransitions&) = default;
};

GraspTransitions countTransitions(const std::vector<RankedGrasp>& a,
                                  const std::vector<RankedGrasp>& b,
                                  const std::vector<GraspPair>& pairs);

}  // namespace graspscope
