// graspscope: engine/eval/verdict_category.h — an evaluation verdict as one colour category and
// as the answer to "failed because …", for pictures, filters and the inspector.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/eval/grasp_evaluation.h"

namespace graspscope {

/// What colours a gripper by verdict. The values are ids into the "verdict" palette
/// (engine/color/colormap), so the numbers are part of the picture and must not change.
enum class VerdictCategory : int {
  RemovedByTopK = 0,        ///< below the frame's 50th best score
  SuccessLowFriction = 1,   ///< force closure at μ ≤ 0.4 (the AP0.4 grasps)
  SuccessMidFriction = 2,   ///< force closure first at μ = 0.6 or 0.8
  SuccessHighFriction = 3,  ///< force closure only at μ = 1.0 or 1.2
  Collision = 4,
  Empty = 5,
  NoContact = 6,
  NoForceClosure = 7,
  RemovedByNms = 8,
  RemovedByObjectCap = 9,
};
inline constexpr int kVerdictCategoryCount = 10;

VerdictCategory verdictCategory(const GraspEvalVerdict& v);
/// "force closure, mu <= 0.4", "collision", … (legends and the inspector).
const char* verdictCategoryName(VerdictCategory c);

/// Which verdicts a picture shows: "evaluated" (the frame's top-K, what AP is computed on),
/// "all", "success", "failed" (evaluated and not force closure), "collision", "empty",
/// "no-contact", "no-force-closure", "removed" (any stage before the top-K), "nms",
/// "object-cap", "top-k", "width-clipped".
struct VerdictFilter {
  std::string name = "evaluated";
  bool matches(const GraspEvalVerdict& v) const;
  /// Parses a name; nullopt for an unknown one.
  static std::optional<VerdictFilter> parse(std::string_view name);
  static const std::vector<std::string>& names();
};

/// The verdict in a few lines for the inspector: stage, object and distance, collision counts
/// per gripper region and source, inner points, contacts and cone angles, force closure per μ.
std::vector<std::string> describeVerdict(const GraspEvalVerdict& v);

}  // namespace graspscope
