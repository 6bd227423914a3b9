// graspscope: engine/eval/grasp_explanation.cpp
#include "engine/eval/grasp_explanation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "engine/core/error.h"
#include "engine/core/reference_sort.h"

namespace graspscope {
namespace {

// The grasps as evaluateFrame sees them after its width clip.
GraspGroup clipped(const GraspGroup& input, double maxWidth) {
  GraspGroup g = input;
  for (Grasp& x : g)
    x.width = std::clamp(x.width, 0.0, maxWidth);
  return g;
}

// Its object's NMS survivors in the cap's order (np.argsort(score)[::-1]), as evaluateFrame
// orders them, and the K-th best score left after the cap.
// The lists are filled in NMS output order, which decides the order of tied scores.
void explainCut(const GraspGroup& g, const std::vector<std::size_t>& kept, const FrameEvaluation& e,
                const EvalOptions& o, GraspExplanation& x) {
  std::vector<std::size_t> same;
  std::vector<double> capScores, scores;
  for (std::size_t i : kept) {
    const GraspEvalVerdict& v = e.verdicts[i];
    if (v.stage != EvalStage::RemovedByObjectCap) scores.push_back(g[i].score);
    if (v.object == x.verdict.object) {
      same.push_back(i);
      capScores.push_back(g[i].score);
    }
  }
  const std::vector<std::size_t> order = numpyArgsortReversed(capScores);
  for (std::size_t k = 0; k < order.size(); ++k)
    if (same[order[k]] == x.row) x.objectPlace = static_cast<int>(k);
  x.objectCandidates = same.size();
  std::sort(scores.begin(), scores.end(), std::greater<>());
  x.topKScore = o.topK > 0 && scores.size() >= o.topK ? scores[o.topK - 1]
                                                      : std::numeric_limits<double>::quiet_NaN();
}

void explainPosition(const FrameEvaluation& e, GraspExplanation& x) {
  const GraspEvalVerdict& v = x.verdict;
  const std::size_t topK = e.accuracy.size();
  if (v.stage != EvalStage::Evaluated || v.rank < 0 || static_cast<std::size_t>(v.rank) >= topK)
    return;
  x.rankWeight = rankWeights(topK)[static_cast<std::size_t>(v.rank)];
  int failed = 0;
  for (std::size_t j = 0; j < kEvalFrictions.size(); ++j) {
    const bool ok = succeedsAt(v.score, j);
    x.earnedPerMu[j] = ok ? x.rankWeight : 0.0;
    x.apContribution += x.earnedPerMu[j] / 6.0;
    failed += ok ? 0 : 1;
  }
  x.apLost = x.rankWeight * failed / 6.0;
  if (failed) x.lossCause = lossCauseOf(v.outcome);
}

}  // namespace

GraspExplanation explainGrasp(const GraspGroup& input, const EvalFrame& frame,
                              const FrameEvaluation& e, std::size_t row, const EvalOptions& o) {
  if (row >= input.size() || row >= e.verdicts.size())
    throw Error("row " + std::to_string(row) + " is out of range: the frame has " +
                std::to_string(input.size()) + " grasps (rows 0–" +
                std::to_string(input.empty() ? 0 : input.size() - 1) + ")");
  const GraspGroup g = clipped(input, o.maxWidth);
  GraspExplanation x;
  x.row = row;
  x.grasp = input[row];
  x.evaluated = g[row];
  x.verdict = e.verdicts[row];
  for (std::size_t j = 0; j < kEvalFrictions.size(); ++j)
    x.coneHalfAngles[j] = std::atan(kEvalFrictions[j]);
  if (x.verdict.score > 0) x.minMu = x.verdict.score;

  const std::vector<std::size_t> kept = graspNms(g, o.nms);
  if (x.verdict.stage == EvalStage::RemovedByNms) {
    x.suppressedBy = nmsSuppressor(g, kept, row, o.nms);
    if (x.suppressedBy >= 0) {
      const Grasp& s = g[static_cast<std::size_t>(x.suppressedBy)];
      x.suppressor = s;
      x.suppressorDistance = graspTranslationDistance(s, g[row]);
      x.suppressorAngle = graspRotationDistance(s, g[row]);
    }
    return x;
  }
  explainCut(g, kept, e, o, x);
  if (x.verdict.stage != EvalStage::Evaluated) return x;

  // The collision check again, this time keeping the points behind its counts.
  const EvalSceneCloud scene = poseEvalScene(frame);
  const std::size_t obj = static_cast<std::size_t>(x.verdict.object);
  GraspEvalVerdict counts;
  EvalCollisionPoints points;
  checkEvalCollision(g[row], x.verdict.object, scene, cropAroundObject(scene, obj, o.cropMargin), o,
                     counts, &points);
  for (const EvalCollisionHit& h : points.hits)
    x.hits.push_back({scene.points[h.point], h.part, scene.source[h.point]});
  for (std::size_t k : points.inner)
    x.innerPoints.push_back(scene.points[k]);
  explainPosition(e, x);
  return x;
}

}  // namespace graspscope
