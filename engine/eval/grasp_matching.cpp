// graspscope: engine/eval/grasp_matching.cpp
#include "engine/eval/grasp_matching.h"

#include <algorithm>
#include <limits>

#include "engine/core/error.h"

namespace graspscope {

const char* graspStateName(GraspState s) {
  switch (s) {
    case GraspState::Success:
      return "success";
    case GraspState::Collision:
      return "collision";
    case GraspState::Empty:
      return "empty";
    case GraspState::NoContact:
      return "no_contact";
    case GraspState::NoForceClosure:
      return "no_force_closure";
  }
  return "unknown";
}

namespace {
GraspState stateOf(EvalOutcome o) {
  switch (o) {
    case EvalOutcome::Success:
      return GraspState::Success;
    case EvalOutcome::Collision:
      return GraspState::Collision;
    case EvalOutcome::Empty:
      return GraspState::Empty;
    case EvalOutcome::NoContact:
      return GraspState::NoContact;
    default:
      return GraspState::NoForceClosure;
  }
}
std::size_t idx(GraspState s) {
  return static_cast<std::size_t>(s);
}
}  // namespace

std::vector<RankedGrasp> rankedGrasps(const GraspGroup& dump,
                                      const std::vector<GraspEvalVerdict>& verdicts,
                                      std::size_t topK) {
  if (dump.size() != verdicts.size())
    throw Error("the dump has " + std::to_string(dump.size()) + " grasps but its verdicts " +
                std::to_string(verdicts.size()) + " rows: they are not of the same dump");
  std::vector<RankedGrasp> out;
  for (std::size_t row = 0; row < dump.size(); ++row) {
    const GraspEvalVerdict& v = verdicts[row];
    if (v.stage != EvalStage::Evaluated || v.rank < 0 || static_cast<std::size_t>(v.rank) >= topK)
      continue;
    out.push_back({row, v.rank, v.modelId, stateOf(v.outcome), v.score, dump[row]});
  }
  std::sort(out.begin(), out.end(),
            [](const RankedGrasp& x, const RankedGrasp& y) { return x.rank < y.rank; });
  return out;
}

std::vector<GraspPair> matchRankedGrasps(const std::vector<RankedGrasp>& a,
                                         const std::vector<RankedGrasp>& b,
                                         const NmsThresholds& t) {
  std::vector<bool> taken(b.size(), false), matchedA(a.size(), false);
  std::vector<GraspPair> pairs;
  for (std::size_t i = 0; i < a.size(); ++i) {
    int best = -1;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < b.size(); ++j) {
      if (taken[j] || b[j].modelId != a[i].modelId) continue;
      const double d = graspTranslationDistance(a[i].grasp, b[j].grasp);
      if (!(d < t.translation) || !(graspRotationDistance(a[i].grasp, b[j].grasp) < t.rotation))
        continue;
      if (d < bestDistance) {  // b is in rank order: on a tie the better rank stays
        bestDistance = d;
        best = static_cast<int>(j);
      }
    }
    if (best < 0) continue;
    taken[static_cast<std::size_t>(best)] = true;
    matchedA[i] = true;
    pairs.push_back({static_cast<int>(i), best});
  }
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!matchedA[i]) pairs.push_back({static_cast<int>(i), -1});
  for (std::size_t j = 0; j < b.size(); ++j)
    if (!taken[j]) pairs.push_back({-1, static_cast<int>(j)});
  return pairs;
}

const char* graspChangeName(GraspChange c) {
  switch (c) {
    case GraspChange::Kept:
      return "success in both";
    case GraspChange::Fixed:
      return "fixed (fails in A, succeeds in B)";
    case GraspChange::Broken:
      return "broken (succeeds in A, fails in B)";
    case GraspChange::Failing:
      return "fails in both";
    case GraspChange::Gone:
      return "only in A";
    case GraspChange::New:
      return "only in B";
  }
  return "unknown";
}

const char* graspChangeShortName(GraspChange c) {
  switch (c) {
    case GraspChange::Kept:
      return "kept";
    case GraspChange::Fixed:
      return "fixed";
    case GraspChange::Broken:
      return "broken";
    case GraspChange::Failing:
      return "failing";
    case GraspChange::Gone:
      return "A only";
    case GraspChange::New:
      return "B only";
  }
  return "?";
}

GraspChange graspChange(const std::vector<RankedGrasp>& a, const std::vector<RankedGrasp>& b,
                        const GraspPair& p) {
  if (p.b < 0) return GraspChange::Gone;
  if (p.a < 0) return GraspChange::New;
  const bool okA = a[static_cast<std::size_t>(p.a)].state == GraspState::Success;
  const bool okB = b[static_cast<std::size_t>(p.b)].state == GraspState::Success;
  return okA ? (okB ? GraspChange::Kept : GraspChange::Broken)
             : (okB ? GraspChange::Fixed : GraspChange::Failing);
}

void GraspTransitions::add(const GraspTransitions& o) {
  for (std::size_t s = 0; s < kGraspStateCount; ++s) {
    for (std::size_t u = 0; u < kGraspStateCount; ++u)
      matched[s][u] += o.matched[s][u];
    gone[s] += o.gone[s];
    added[s] += o.added[s];
  }
}

std::size_t GraspTransitions::matchedCount() const {
  std::size_t n = 0;
  for (const auto& row : matched)
    for (std::size_t c : row)
      n += c;
  return n;
}

std::size_t GraspTransitions::changedCount() const {
  std::size_t n = matchedCount();
  for (std::size_t s = 0; s < kGraspStateCount; ++s)
    n -= matched[s][s];
  return n;
}

std::size_t GraspTransitions::goneCount() const {
  std::size_t n = 0;
  for (std::size_t c : gone)
    n += c;
  return n;
}

std::size_t GraspTransitions::addedCount() const {
  std::size_t n = 0;
  for (std::size_t c : added)
    n += c;
  return n;
}

GraspTransitions countTransitions(const std::vector<RankedGrasp>& a,
                                  const std::vector<RankedGrasp>& b,
                                  const std::vector<GraspPair>& pairs) {
  GraspTransitions t;
  for (const GraspPair& p : pairs) {
    if (p.a >= 0 && p.b >= 0) {
      ++t.matched[idx(a[static_cast<std::size_t>(p.a)].state)]
                 [idx(b[static_cast<std::size_t>(p.b)].state)];
    } else if (p.a >= 0) {
      ++t.gone[idx(a[static_cast<std::size_t>(p.a)].state)];
    } else {
      ++t.added[idx(b[static_cast<std::size_t>(p.b)].state)];
    }
  }
  return t;
}

}  // namespace graspscope
