// graspscope: engine/gsnet/net/gsnet_loss.cpp — GSNet's training loss.
#include "engine/gsnet/net/gsnet_loss.h"

#include <ATen/ATen.h>

#include <stdexcept>

namespace graspscope::gsnet {
namespace {

// Mean of `values` where `mask`; 0 (still attached to the graph) for an empty mask.
at::Tensor maskedMean(const at::Tensor& values, const at::Tensor& mask) {
  const at::Tensor m = mask.to(values.scalar_type());
  const at::Tensor count = m.sum();
  return (values * m).sum() / count.clamp_min(1.0);
}

at::Tensor smoothL1(const at::Tensor& a, const at::Tensor& b) {
  return at::smooth_l1_loss(a, b.to(a.scalar_type()), at::Reduction::None, 1.0);
}

void requireSameShape(const at::Tensor& a, const at::Tensor& b, const char* what) {
  if (a.sizes() != b.sizes())
    throw std::invalid_argument(std::string("gsnet loss: ") + what + " shapes differ");
}

}  // namespace

GsnetLosses computeGsnetLoss(const GsnetLossInputs& in) {
  GsnetLosses out;
  const at::Tensor objLabel = in.objectnessLabel.to(at::kLong);
  if (in.objectnessScore.dim() != 3 || in.objectnessScore.size(1) != 2)
    throw std::invalid_argument("gsnet loss: objectness score must be (B,2,N)");
  out.objectness = at::cross_entropy_loss(in.objectnessScore, objLabel);
  {
    at::NoGradGuard noGrad;
    const at::Tensor pred = in.objectnessScore.argmax(1);
    const at::Tensor hit = (pred == objLabel).to(at::kFloat);
    out.objectnessAcc = hit.mean();
    out.objectnessPrec = maskedMean(hit, pred == 1);
    out.objectnessRecall = maskedMean(hit, objLabel == 1);
  }

  at::Tensor gScore = in.graspnessScore, gLabel = in.graspnessLabel;
  if (gScore.dim() == 3) gScore = gScore.squeeze(1);
  if (gLabel.dim() == 3) gLabel = gLabel.squeeze(-1);
  requireSameShape(gScore, gLabel, "graspness");
  const at::Tensor objMask = objLabel == 1;
  out.graspness = maskedMean(smoothL1(gScore, gLabel), objMask);
  {
    at::NoGradGuard noGrad;
    const at::Tensor p = at::trunc(gScore.detach().clamp(0.0, 0.99) * 20.0);
    const at::Tensor l = at::trunc(gLabel.to(gScore.scalar_type()).clamp(0.0, 0.99) * 20.0);
    out.rankError = maskedMean((p - l).abs() / 20.0, objMask);
  }

  requireSameShape(in.viewScore, in.viewLabel, "view");
  out.view = smoothL1(in.viewScore, in.viewLabel).mean();
  requireSameShape(in.scorePred, in.scoreLabel, "score");
  out.score = smoothL1(in.scorePred, in.scoreLabel).mean();
  requireSameShape(in.widthPred, in.widthLabel, "width");
  out.width = maskedMean(smoothL1(in.widthPred, in.widthLabel * 10.0), in.scoreLabel > 0);

  out.total = out.objectness + kGraspnessWeight * out.graspness + kViewWeight * out.view +
              kScoreWeight * out.score + kWidthWeight * out.width;
  return out;
}

}  // namespace graspscope::gsnet
