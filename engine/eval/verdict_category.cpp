// graspscope: engine/eval/verdict_category.cpp
#include "engine/eval/verdict_category.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace graspscope {

VerdictCategory verdictCategory(const GraspEvalVerdict& v) {
  switch (v.stage) {
    case EvalStage::RemovedByNms:
      return VerdictCategory::RemovedByNms;
    case EvalStage::RemovedByObjectCap:
      return VerdictCategory::RemovedByObjectCap;
    case EvalStage::RemovedByTopK:
      return VerdictCategory::RemovedByTopK;
    case EvalStage::Evaluated:
      break;
  }
  switch (v.outcome) {
    case EvalOutcome::Success:
      // Scores sit on the ladder 0.2 … 1.2; compare with margins against float noise.
      if (v.score <= 0.4 + 1e-6) return VerdictCategory::SuccessLowFriction;
      if (v.score <= 0.8 + 1e-6) return VerdictCategory::SuccessMidFriction;
      return VerdictCategory::SuccessHighFriction;
    case EvalOutcome::Collision:
      return VerdictCategory::Collision;
    case EvalOutcome::Empty:
      return VerdictCategory::Empty;
    case EvalOutcome::NoContact:
      return VerdictCategory::NoContact;
    case EvalOutcome::NoForceClosure:
    case EvalOutcome::NotEvaluated:
      return VerdictCategory::NoForceClosure;
  }
  return VerdictCategory::NoForceClosure;
}

const char* verdictCategoryName(VerdictCategory c) {
  switch (c) {
    case VerdictCategory::RemovedByTopK:
      return "removed: below top-K";
    case VerdictCategory::SuccessLowFriction:
      return "force closure, mu <= 0.4";
    case VerdictCategory::SuccessMidFriction:
      return "force closure, mu 0.6-0.8";
    case VerdictCategory::SuccessHighFriction:
      return "force closure, mu 1.0-1.2";
    case VerdictCategory::Collision:
      return "collision";
    case VerdictCategory::Empty:
      return "empty";
    case VerdictCategory::NoContact:
      return "no contact";
    case VerdictCategory::NoForceClosure:
      return "no force closure";
    case VerdictCategory::RemovedByNms:
      return "removed: NMS";
    case VerdictCategory::RemovedByObjectCap:
      return "removed: per-object cap";
  }
  return "?";
}

const std::vector<std::string>& VerdictFilter::names() {
  static const std::vector<std::string> n = {
      "evaluated",  "all",        "success",          "failed",  "collision",
      "empty",      "no-contact", "no-force-closure", "removed", "nms",
      "object-cap", "top-k",      "width-clipped"};
  return n;
}

std::optional<VerdictFilter> VerdictFilter::parse(std::string_view name) {
  const auto& n = names();
  if (std::find(n.begin(), n.end(), name) == n.end()) return std::nullopt;
  return VerdictFilter{std::string(name)};
}

bool VerdictFilter::matches(const GraspEvalVerdict& v) const {
  const bool evaluated = v.stage == EvalStage::Evaluated;
  if (name == "all") return true;
  if (name == "evaluated") return evaluated;
  if (name == "success") return evaluated && v.outcome == EvalOutcome::Success;
  if (name == "failed") return evaluated && v.outcome != EvalOutcome::Success;
  if (name == "collision") return evaluated && v.outcome == EvalOutcome::Collision;
  if (name == "empty") return evaluated && v.outcome == EvalOutcome::Empty;
  if (name == "no-contact") return evaluated && v.outcome == EvalOutcome::NoContact;
  if (name == "no-force-closure") return evaluated && v.outcome == EvalOutcome::NoForceClosure;
  if (name == "removed") return !evaluated;
  if (name == "nms") return v.stage == EvalStage::RemovedByNms;
  if (name == "object-cap") return v.stage == EvalStage::RemovedByObjectCap;
  if (name == "top-k") return v.stage == EvalStage::RemovedByTopK;
  if (name == "width-clipped") return v.widthClipped != 0;
  return false;
}

namespace {
std::string format(const char* fmt, double a, double b = 0, double c = 0, double d = 0,
                   double e = 0, double f = 0, double g = 0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, fmt, a, b, c, d, e, f, g);
  return buf;
}
}  // namespace

std::vector<std::string> describeVerdict(const GraspEvalVerdict& v) {
  std::vector<std::string> lines;
  lines.push_back(std::string("verdict: ") + verdictCategoryName(verdictCategory(v)));
  if (v.widthClipped != 0)
    lines.push_back(v.widthClipped > 0 ? "width cut to 0.1 m" : "negative width raised to 0");
  if (v.object >= 0)
    lines.push_back(format("object %.0f (model %.0f), %.1f mm from its nearest model point",
                           v.object, v.modelId, v.objectDistance * 1000));
  if (v.stage != EvalStage::Evaluated) return lines;
  lines.push_back(format("rank %.0f among the evaluated", v.rank));
  lines.push_back(format("colliding points: left %.0f, right %.0f, bottom %.0f", v.leftPoints,
                         v.rightPoints, v.bottomPoints));
  lines.push_back(format("  by source: table %.0f, own object %.0f, other objects %.0f",
                         v.tablePoints, v.ownObjectPoints, v.otherObjectPoints));
  lines.push_back(format("points between the fingers: %.0f", v.innerPoints));
  if (v.outcome == EvalOutcome::Collision || v.outcome == EvalOutcome::Empty) return lines;
  lines.push_back(std::string("contact model: ") + contactModelName(v.contactModel));
  lines.push_back(format("contacts %.0f, cone angles %.1f and %.1f deg", v.contacts,
                         v.angle1 * 180 / M_PI, v.angle2 * 180 / M_PI));
  // Where the jaws touched and which way the surface faced there: the reason for the angles.
  const Eigen::Vector3d* jaws[2][2] = {{&v.contact1, &v.normal1}, {&v.contact2, &v.normal2}};
  for (int j = 0; j < 2; ++j) {
    const Eigen::Vector3d& p = *jaws[j][0];
    const Eigen::Vector3d& n = *jaws[j][1];
    if (std::isnan(p.x())) {
      lines.push_back(format("  jaw %.0f: no contact", j + 1));
    } else if (std::isnan(n.x())) {
      lines.push_back(format("  jaw %.0f at (%.1f, %.1f, %.1f) mm, no normal", j + 1, p.x() * 1000,
                             p.y() * 1000, p.z() * 1000));
    } else {
      lines.push_back(format("  jaw %.0f at (%.1f, %.1f, %.1f) mm, normal (%.2f, %.2f, %.2f)",
                             j + 1, p.x() * 1000, p.y() * 1000, p.z() * 1000, n.x(), n.y(), n.z()));
    }
  }
  std::string fc = "force closure:";
  for (std::size_t k = 0; k < kEvalFrictions.size(); ++k)
    fc += format(" %.1f", kEvalFrictions[k]) + (v.forceClosure[k] > 0    ? "+"
                                                : v.forceClosure[k] == 0 ? "-"
                                                                         : "?");
  lines.push_back(fc);
  lines.push_back(v.score > 0 ? format("score (smallest mu): %.1f", v.score)
                              : std::string("score: none (-1)"));
  return lines;
}

}  // namespace graspscope
