// graspscope: app/session/explanation_text.cpp — an explanation as JSON (`explain --json`) and as
// lines for a terminal.
#include <cmath>
#include <cstdio>
#include <string>

#include "app/session/explain_request.h"

namespace graspscope::app {
namespace {

constexpr double kDegrees = 180.0 / 3.14159265358979323846;

// %.17g round-trips a double, so the JSON holds the evaluator's values bit for bit.
std::string num(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}
std::string vec(const Eigen::Vector3d& v) {
  if (!v.allFinite()) return "null";
  return "[" + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + "]";
}
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) continue;
    out += c;
  }
  return out + "\"";
}

const char* stageKey(EvalStage s) {
  switch (s) {
    case EvalStage::Evaluated:
      return "evaluated";
    case EvalStage::RemovedByNms:
      return "nms";
    case EvalStage::RemovedByObjectCap:
      return "object_cap";
    case EvalStage::RemovedByTopK:
      return "top_k";
  }
  return "unknown";
}
const char* outcomeKey(EvalOutcome o) {
  switch (o) {
    case EvalOutcome::Success:
      return "success";
    case EvalOutcome::Collision:
      return "collision";
    case EvalOutcome::Empty:
      return "empty";
    case EvalOutcome::NoContact:
      return "no_contact";
    case EvalOutcome::NoForceClosure:
      return "no_force_closure";
    case EvalOutcome::NotEvaluated:
      return "not_evaluated";
  }
  return "unknown";
}

std::string graspJson(const Grasp& g) {
  std::string r = "[";
  for (int i = 0; i < 3; ++i)
    r += std::string(i ? ", " : "") + "[" + num(g.rotation(i, 0)) + ", " + num(g.rotation(i, 1)) +
         ", " + num(g.rotation(i, 2)) + "]";
  return "{\"score\": " + num(g.score) + ", \"width\": " + num(g.width) +
         ", \"height\": " + num(g.height) + ", \"depth\": " + num(g.depth) +
         ", \"rotation\": " + r + "], \"translation\": " + vec(g.translation) +
         ", \"object_id\": " + num(g.objectId) + "}";
}

std::string sourceJson(const ExplainedGrasp& x, int object) {
  return object < 0 ? std::string("\"table\"")
                    : std::to_string(x.modelIds[static_cast<std::size_t>(object)]);
}

std::string collisionJson(const ExplainedGrasp& x) {
  const GraspExplanation& e = x.explanation;
  const GraspEvalVerdict& v = e.verdict;
  if (v.stage != EvalStage::Evaluated) return "null";
  std::string hits;
  for (const ExplainedHit& h : e.hits)
    hits += std::string(hits.empty() ? "" : ",\n      ") + "{\"part\": \"" +
            evalGripperPartName(h.part) + "\", \"point\": " + vec(h.point) +
            ", \"source\": " + sourceJson(x, h.object) + "}";
  return "{\"collided\": " + std::string(v.outcome == EvalOutcome::Collision ? "true" : "false") +
         ", \"points\": {\"left_finger\": " + std::to_string(v.leftPoints) +
         ", \"right_finger\": " + std::to_string(v.rightPoints) +
         ", \"palm\": " + std::to_string(v.bottomPoints) + "}" +
         ", \"by_source\": {\"table\": " + std::to_string(v.tablePoints) +
         ", \"own_object\": " + std::to_string(v.ownObjectPoints) +
         ", \"other_objects\": " + std::to_string(v.otherObjectPoints) + "}" +
         ",\n    \"hits\": [" + (hits.empty() ? "" : "\n      " + hits + "\n    ") + "]}";
}

}  // namespace

std::string explanationJson(const ExplainedGrasp& x) {
  const GraspExplanation& e = x.explanation;
  const GraspEvalVerdict& v = e.verdict;
  const bool evaluated = v.stage == EvalStage::Evaluated;
  std::string j = "{\n";
  const auto field = [&](const std::string& key, const std::string& value) {
    j += "  \"" + key + "\": " + value + ",\n";
  };
  field("dump_file", quoted(x.dumpFile));
  field("row", std::to_string(e.row));
  field("rows", std::to_string(x.rows));
  field("grasp", graspJson(e.grasp));
  field("width_clipped", std::to_string(v.widthClipped));
  field("evaluated_width", num(e.evaluated.width));
  field("stage", quoted(stageKey(v.stage)));
  field("outcome", quoted(outcomeKey(v.outcome)));
  field("rank", v.rank >= 0 ? std::to_string(v.rank) : "null");
  field("object", v.object < 0 ? "null"
                               : "{\"index\": " + std::to_string(v.object) + ", \"model_id\": " +
                                     std::to_string(v.modelId) + ", \"name\": " +
                                     quoted(x.objectNames[static_cast<std::size_t>(v.object)]) +
                                     ", \"distance\": " + num(v.objectDistance) + "}");
  field("nms", "{\"suppressed_by\": " +
                   (e.suppressedBy >= 0 ? std::to_string(e.suppressedBy) : std::string("null")) +
                   ", \"distance\": " + (e.suppressedBy >= 0 ? num(e.suppressorDistance) : "null") +
                   ", \"angle_deg\": " +
                   (e.suppressedBy >= 0 ? num(e.suppressorAngle * kDegrees) : "null") + "}");
  field("object_cap", e.objectPlace < 0
                          ? "null"
                          : "{\"place\": " + std::to_string(e.objectPlace) +
                                ", \"candidates\": " + std::to_string(e.objectCandidates) + "}");
  field("top_k_score", v.stage == EvalStage::RemovedByNms ? "null" : num(e.topKScore));
  field("collision", collisionJson(x));
  field("inner_points", evaluated ? std::to_string(v.innerPoints) : "null");
  field("contact_model", quoted(contactModelName(v.contactModel)));
  const bool scored = v.contactModel != ContactModel::None;
  field("contacts", scored ? "[" + vec(v.contact1) + ", " + vec(v.contact2) + "]" : "null");
  field("normals", scored ? "[" + vec(v.normal1) + ", " + vec(v.normal2) + "]" : "null");
  const bool twoContacts =
      v.outcome == EvalOutcome::Success || v.outcome == EvalOutcome::NoForceClosure;
  field("cone_angles_deg",
        twoContacts ? "[" + num(v.angle1 * kDegrees) + ", " + num(v.angle2 * kDegrees) + "]"
                    : "null");
  std::string fc;
  for (std::size_t k = 0; k < kEvalFrictions.size(); ++k)
    fc += std::string(k ? ", " : "") + "{\"mu\": " + num(kEvalFrictions[k]) +
          ", \"half_angle_deg\": " + num(e.coneHalfAngles[k] * kDegrees) + ", \"closes\": " +
          (v.forceClosure[k] < 0 ? "null"
           : v.forceClosure[k]   ? "true"
                                 : "false") +
          "}";
  field("friction", "[" + fc + "]");
  field("min_mu", e.minMu ? num(*e.minMu) : "null");
  field("score", num(v.score));
  field("rank_weight", num(e.rankWeight));
  std::string perMu;
  for (std::size_t k = 0; k < 6; ++k)
    perMu += std::string(k ? ", " : "") + num(e.earnedPerMu[k]);
  field("ap_contribution", num(e.apContribution));
  field("ap_contribution_per_mu", "[" + perMu + "]");
  field("ap_lost", num(e.apLost));
  field("loss_cause", e.lossCause ? quoted(lossCauseName(*e.lossCause)) : "null");
  field("frame_ap", num(x.frameAp));
  j += "  \"seconds\": {\"load\": " + num(x.loadSeconds) +
       ", \"evaluate\": " + num(x.evaluateSeconds) + "}\n}\n";
  return j;
}

namespace {
std::string fmt(const char* f, double a, double b = 0, double c = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}
}  // namespace

std::string explanationText(const ExplainedGrasp& x) {
  const GraspExplanation& e = x.explanation;
  const GraspEvalVerdict& v = e.verdict;
  std::string t =
      x.dumpFile + " row " + std::to_string(e.row) + " of " + std::to_string(x.rows) + "\n";
  t += "  grasp       " +
       fmt("score %.4f, width %.4f m, depth %.4f m", e.grasp.score, e.grasp.width, e.grasp.depth);
  if (v.widthClipped) t += fmt(" (width clipped to %.4f m)", e.evaluated.width);
  t += "\n";
  if (v.stage == EvalStage::RemovedByNms) {
    t += "  stage       removed by NMS";
    if (e.suppressedBy >= 0)
      t += ": suppressed by row " + std::to_string(e.suppressedBy) +
           fmt(", %.1f mm and %.1f° away (thresholds 30 mm, 30°)", e.suppressorDistance * 1000,
               e.suppressorAngle * kDegrees);
    return t + "\n  AP          none: it never reached the ranking\n";
  }
  t += "  object      model " + std::to_string(v.modelId) + " (" +
       x.objectNames[static_cast<std::size_t>(v.object)] + ")" +
       fmt(", %.1f mm from its nearest model point\n", v.objectDistance * 1000);
  t += "  per object  place " + std::to_string(e.objectPlace + 1) + " of " +
       std::to_string(e.objectCandidates) + " by score (the cap keeps 10)\n";
  if (v.stage != EvalStage::Evaluated) {
    t += std::string("  stage       ") + evalStageName(v.stage);
    if (v.stage == EvalStage::RemovedByTopK)
      t += fmt(": score %.6g below the K-th best, %.6g", e.evaluated.score, e.topKScore);
    return t + "\n  AP          none: it never reached the ranking\n";
  }
  const bool ranked = e.rankWeight > 0;
  t += "  rank        " + std::to_string(v.rank + 1) +
       (ranked ? fmt(" (position weight %.5f)\n", e.rankWeight)
               : std::string(": evaluated, but beyond the top K (a tie with the K-th score kept "
                             "it), so it holds no position and no AP\n"));
  t += "  collision   " + std::string(v.outcome == EvalOutcome::Collision ? "yes" : "no") + ": " +
       std::to_string(v.leftPoints) + " scene points in the left finger, " +
       std::to_string(v.rightPoints) + " in the right, " + std::to_string(v.bottomPoints) +
       " in the palm (" + std::to_string(v.tablePoints) + " table, " +
       std::to_string(v.ownObjectPoints) + " own object, " + std::to_string(v.otherObjectPoints) +
       " other objects)\n";
  if (v.outcome == EvalOutcome::Collision)
    return t + (ranked ? "  AP          " + fmt("lost %.5f (%.3f AP points) to collision\n",
                                                e.apLost, e.apLost * 100)
                       : std::string());
  t += "  empty       " + std::string(v.outcome == EvalOutcome::Empty ? "yes" : "no") + ": " +
       std::to_string(v.innerPoints) + " points between the fingers (empty below 10)\n";
  if (v.outcome != EvalOutcome::Empty) {
    t += std::string("  contacts    ") + std::to_string(v.contacts) + " on the " +
         contactModelName(v.contactModel);
    if (v.outcome == EvalOutcome::Success || v.outcome == EvalOutcome::NoForceClosure)
      t += fmt(": cone angles %.2f° and %.2f°", v.angle1 * kDegrees, v.angle2 * kDegrees);
    t += "\n  closure     ";
    t += e.minMu ? fmt("closes from mu = %.1f (half-angle %.2f°)", *e.minMu,
                       std::atan(*e.minMu) * kDegrees)
                 : std::string("no mu up to 1.2 closes it");
    t += "\n";
  }
  if (!ranked) return t;
  t += "  AP          " + fmt("earned %.5f, lost %.5f", e.apContribution, e.apLost);
  if (e.lossCause) t += std::string(" to ") + lossCauseName(*e.lossCause);
  t += fmt(" (frame AP %.4f)\n", x.frameAp * 100);
  return t;
}

}  // namespace graspscope::app
