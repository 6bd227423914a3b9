// graspscope: engine/eval/ap_decomposition.cpp
#include "engine/eval/ap_decomposition.h"

#include <algorithm>

namespace graspscope {

const char* lossCauseName(LossCause cause) {
  switch (cause) {
    case LossCause::Collision:
      return "collision";
    case LossCause::Empty:
      return "empty";
    case LossCause::NoContact:
      return "no_contact";
    case LossCause::NoForceClosure:
      return "no_force_closure";
    case LossCause::Unfilled:
      return "unfilled";
  }
  return "unknown";
}

LossCause lossCauseOf(EvalOutcome outcome) {
  switch (outcome) {
    case EvalOutcome::Collision:
      return LossCause::Collision;
    case EvalOutcome::Empty:
      return LossCause::Empty;
    case EvalOutcome::NoContact:
      return LossCause::NoContact;
    default:  // contacts, but its μ lies above the one asked, or no μ closes it
      return LossCause::NoForceClosure;
  }
}

void ApShare::add(const ApShare& other, double scale) {
  for (std::size_t j = 0; j < 6; ++j) {
    earned[j] += scale * other.earned[j];
    for (std::size_t c = 0; c < kLossCauseCount; ++c)
      lost[c][j] += scale * other.lost[c][j];
  }
}

double ApShare::total(std::size_t j) const {
  double t = earned[j];
  for (std::size_t c = 0; c < kLossCauseCount; ++c)
    t += lost[c][j];
  return t;
}

std::vector<double> rankWeights(std::size_t topK) {
  std::vector<double> w(topK, 0.0);
  double tail = 0;  // Σ_{k=i..K} 1/k, from the last position up
  for (std::size_t i = topK; i-- > 0;) {
    tail += 1.0 / static_cast<double>(i + 1);
    w[i] = tail / static_cast<double>(topK);
  }
  return w;
}

FrameApShares decomposeFrameAp(const FrameEvaluation& e) {
  const std::size_t topK = e.accuracy.size();
  const std::vector<double> w = rankWeights(topK);
  // The ranked grasps by position (verdict.rank is their place among the evaluated).
  std::vector<const GraspEvalVerdict*> ranked(topK, nullptr);
  for (const GraspEvalVerdict& v : e.verdicts)
    if (v.stage == EvalStage::Evaluated && v.rank >= 0 && static_cast<std::size_t>(v.rank) < topK)
      ranked[static_cast<std::size_t>(v.rank)] = &v;
  FrameApShares out;
  for (std::size_t j = 0; j < kEvalFrictions.size(); ++j) {
    double earned = 0;
    for (std::size_t k = 0; k < topK; ++k)
      earned += e.accuracy[k][j];
    out.frame.earned[j] = topK ? earned / static_cast<double>(topK) : 0.0;
  }
  for (std::size_t i = 0; i < topK; ++i) {
    const GraspEvalVerdict* v = ranked[i];
    if (!v) {
      for (std::size_t j = 0; j < 6; ++j)
        out.frame.lost[static_cast<std::size_t>(LossCause::Unfilled)][j] += w[i];
      continue;
    }
    ApShare& object = out.objects[v->modelId];
    for (std::size_t j = 0; j < 6; ++j) {
      if (succeedsAt(v->score, j)) {
        object.earned[j] += w[i];
        continue;
      }
      const LossCause cause = lossCauseOf(v->outcome);
      object.lost[static_cast<std::size_t>(cause)][j] += w[i];
      out.frame.lost[static_cast<std::size_t>(cause)][j] += w[i];
    }
  }
  return out;
}

std::vector<LostPosition> worstLostPositions(const std::vector<GraspEvalVerdict>& verdicts,
                                             std::size_t topK, std::size_t count) {
  const std::vector<double> w = rankWeights(topK);
  std::vector<LostPosition> out;
  for (std::size_t row = 0; row < verdicts.size(); ++row) {
    const GraspEvalVerdict& v = verdicts[row];
    if (v.stage != EvalStage::Evaluated || v.rank < 0 || static_cast<std::size_t>(v.rank) >= topK)
      continue;
    int failed = 0;
    for (std::size_t j = 0; j < kEvalFrictions.size(); ++j)
      failed += succeedsAt(v.score, j) ? 0 : 1;
    if (failed == 0) continue;
    LostPosition p;
    p.row = row;
    p.rank = v.rank;
    p.modelId = v.modelId;
    p.cause = lossCauseOf(v.outcome);
    p.lost = w[static_cast<std::size_t>(v.rank)] * failed / 6.0;
    p.closesAt = v.score > 0 ? v.score : 0;
    out.push_back(p);
  }
  std::sort(out.begin(), out.end(), [](const LostPosition& a, const LostPosition& b) {
    return a.lost != b.lost ? a.lost > b.lost : a.rank < b.rank;
  });
  if (out.size() > count) out.resize(count);
  return out;
}

}  // namespace graspscope
