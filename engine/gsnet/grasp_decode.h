// graspscope: engine/gsnet/grasp_decode.h — GSNet's pred_decode: one grasp per seed from the
// SWADNet score and width maps (reference §6.6).
#pragma once

#include <Eigen/Core>
#include <span>

#include "engine/grasp/grasp.h"

namespace graspscope::gsnet {

/// Decodes one sample. For seed i: the (angle, depth) cell with the highest score among its 48
/// (`scores` and `widths` are seeds × 12 × 4, row-major; first maximum on ties, like
/// torch.max); angle = (idx / 4)·π/12, depth = (idx % 4 + 1)·0.01, width = 1.2·width[idx]/10
/// clamped to [0, 0.1]; rotation = viewpointToMatrix(−topViewXyz[i], angle); height 0.02;
/// translation = seeds[i]; object id −1; the score as predicted (not clamped). Values are the
/// float32 results GSNet writes, widened to double. Grasps come out in seed order. Throws
/// graspscope::Error when the sizes disagree.
GraspGroup decodeGrasps(std::span<const Eigen::Vector3f> seeds,
                        std::span<const Eigen::Vector3f> topViewXyz, std::span<const float> scores,
                        std::span<const float> widths);

}  // namespace graspscope::gsnet
