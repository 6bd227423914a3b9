// graspscope: engine/gsnet/rank_error.h — GSNet's logged ranking errors (reference §6.8): how
// far a regression lands from its label in twentieths.
#pragma once

#include <cstdint>
#include <span>

#include "engine/gsnet/gsnet_constants.h"

namespace graspscope::gsnet {

/// Mean of |trunc(20·clamp(pred, 0, 0.99)) − trunc(20·clamp(label, 0, 0.99))| / 20 over the
/// entries where `mask` is non-zero (all entries when `mask` is empty), in float32 like
/// loss.py's stage1_graspness_acc_rank_error (mask = objectness label). NaN when no entry is
/// selected, as torch's mean of an empty tensor. Throws graspscope::Error on a size mismatch.
float rankError(std::span<const float> pred, std::span<const float> label,
                std::span<const std::uint8_t> mask = {});

/// The paper's view-wise ranking error: rankError of the predicted view scores against the
/// view graspness labels over all seeds × numViews entries (both row-major seeds × views).
/// Throws graspscope::Error when the sizes differ or are not whole rows of numViews.
float viewRankError(std::span<const float> viewScores, std::span<const float> viewGraspness,
                    int numViews = kNumViews);

}  // namespace graspscope::gsnet
