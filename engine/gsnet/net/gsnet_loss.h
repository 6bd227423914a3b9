// graspscope: engine/gsnet/net/gsnet_loss.h — GSNet's training loss (§6.8).
#pragma once

#include <ATen/core/Tensor.h>

namespace graspscope::gsnet {

/// Predictions and labels of one batch.
struct GsnetLossInputs {
  at::Tensor objectnessScore;  ///< (B,2,N) logits
  at::Tensor objectnessLabel;  ///< (B,N) int64 (seg > 0)
  at::Tensor graspnessScore;   ///< (B,N) (a (B,1,N) is squeezed)
  at::Tensor graspnessLabel;   ///< (B,N) (a (B,N,1) is squeezed)
  at::Tensor viewScore;        ///< (B,M,V)
  at::Tensor viewLabel;        ///< (B,M,V) batch_grasp_view_graspness
  at::Tensor scorePred;        ///< (B,M,A,D)
  at::Tensor scoreLabel;       ///< (B,M,A,D) score target (0 = no grasp)
  at::Tensor widthPred;        ///< (B,M,A,D) predicted width × 10
  at::Tensor widthLabel;       ///< (B,M,A,D) width in metres (scaled by 10 here)
};

/// Every term separately, the weighted total and the logged statistics (all 0-d tensors).
struct GsnetLosses {
  at::Tensor total;       ///< obj + 10·gness + 100·view + 15·score + 10·width
  at::Tensor objectness;  ///< cross entropy, mean over all points
  at::Tensor graspness;   ///< SmoothL1 (β 1) mean over points with objectness label 1
  at::Tensor view;        ///< SmoothL1 mean
  at::Tensor score;       ///< SmoothL1 mean over all cells
  at::Tensor width;       ///< SmoothL1 against 10·width, mean over cells with score label > 0
  at::Tensor rankError;  ///< mean |trunc(20·clamp(pred)) − trunc(20·clamp(label))| / 20, objects
  at::Tensor objectnessAcc, objectnessPrec, objectnessRecall;  ///< stage-1 statistics
};

/// Loss weights of GSNet's loss.py.
inline constexpr double kGraspnessWeight = 10.0, kViewWeight = 100.0, kScoreWeight = 15.0,
                        kWidthWeight = 10.0;

/// GSNet's loss. Deviation: a masked mean over an empty mask (no object points, no positive
/// score cell) is 0 instead of torch's NaN, so one degenerate sample cannot poison training.
GsnetLosses computeGsnetLoss(const GsnetLossInputs& in);

}  // namespace graspscope::gsnet
