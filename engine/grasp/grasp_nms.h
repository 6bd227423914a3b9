// graspscope: engine/grasp/grasp_nms.h — greedy grasp NMS with graspnetAPI's semantics.
#pragma once

#include <cstddef>
#include <vector>

#include "engine/grasp/grasp.h"

namespace graspscope {

/// Thresholds of grasp NMS: a kept grasp suppresses every later (lower-scored) grasp whose
/// translation is closer than `translation` metres AND whose rotation differs by less than
/// `rotation` radians (both strict). Defaults are graspnetAPI's GraspGroup.nms.
struct NmsThresholds {
  double translation = 0.03;
  double rotation = 30.0 / 180.0 * 3.14159265358979323846;
};

/// The definition, O(N²): scores descending (ties keep input order), then the greedy sweep of
/// grasp_nms.cpp with its floating-point order (reference §3). Returns the kept indices in
/// output order (score descending). The 180° flipped twin of a grasp is not merged.
std::vector<std::size_t> graspNmsReference(const GraspGroup& grasps, const NmsThresholds& t = {});

/// The same result, found through a spatial hash of translations with cells of the
/// translation threshold, so each grasp is compared only with its 27 neighbouring cells.
std::vector<std::size_t> graspNms(const GraspGroup& grasps, const NmsThresholds& t = {});

/// Which grasp removed `row` in the greedy sweep: the first kept grasp before it in score order
/// that is within both thresholds (the row of `grasps`), or −1 when `row` was kept.
/// `kept` is graspNms's output for the same grasps and thresholds.
long nmsSuppressor(const GraspGroup& grasps, const std::vector<std::size_t>& kept, std::size_t row,
                   const NmsThresholds& t = {});

/// Rotation angle between two grasps as the reference computes it.
double graspRotationDistance(const Grasp& a, const Grasp& b);
/// Translation distance as the reference computes it.
double graspTranslationDistance(const Grasp& a, const Grasp& b);

}  // namespace graspscope
