// graspscope: engine/annotation/annotations.cpp
#include "engine/annotation/annotations.h"

#include <Eigen/LU>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <sstream>

#include "engine/core/error.h"

namespace graspscope {

namespace {

struct ReasonNames {
  BadReason reason;
  const char* name;
  const char* key;
};

// One table, so the UI name and the file name of a reason cannot drift apart.
constexpr ReasonNames kReasons[] = {
    {BadReason::None, "none", "none"},
    {BadReason::CollidesWithTable, "collides with table", "collides_with_table"},
    {BadReason::CollidesWithObject, "collides with object", "collides_with_object"},
    {BadReason::Empty, "empty (closes on nothing)", "empty"},
    {BadReason::Slips, "slips", "slips"},
    {BadReason::WrongObject, "wrong object", "wrong_object"},
    {BadReason::Unreachable, "unreachable", "unreachable"},
    {BadReason::Other, "other", "other"},
};

const ReasonNames& reasonEntry(BadReason reason) {
  for (const auto& r : kReasons)
    if (r.reason == reason) return r;
  return kReasons[0];
}

// Process-wide, so revisions of different sessions never coincide.
std::atomic<std::uint64_t> revisionCounter{0};

}  // namespace

const char* badReasonName(BadReason reason) {
  return reasonEntry(reason).name;
}
const char* badReasonKey(BadReason reason) {
  return reasonEntry(reason).key;
}

std::optional<BadReason> parseBadReason(std::string_view key) {
  for (const auto& r : kReasons)
    if (key == r.key) return r.reason;
  return std::nullopt;
}

const std::vector<BadReason>& allBadReasons() {
  static const std::vector<BadReason> all = [] {
    std::vector<BadReason> v;
    for (const auto& r : kReasons)
      v.push_back(r.reason);
    return v;
  }();
  return all;
}

const char* graspVerdictKey(GraspVerdict verdict) {
  switch (verdict) {
    case GraspVerdict::Good:
      return "good";
    case GraspVerdict::Bad:
      return "bad";
    case GraspVerdict::Unset:
      break;
  }
  return "unset";
}

std::optional<GraspVerdict> parseGraspVerdict(std::string_view key) {
  if (key == "unset") return GraspVerdict::Unset;
  if (key == "good") return GraspVerdict::Good;
  if (key == "bad") return GraspVerdict::Bad;
  return std::nullopt;
}

const char* pointLabelName(PointLabel label) {
  switch (label) {
    case PointLabel::Graspable:
      return "graspable";
    case PointLabel::NotGraspable:
      return "not graspable";
    case PointLabel::Ignore:
      return "ignore";
    case PointLabel::Unlabelled:
      break;
  }
  return "unlabelled";
}

bool operator==(const GraspAnnotation& a, const GraspAnnotation& b) {
  return a.graspIndex == b.graspIndex && a.grasp.toRow() == b.grasp.toRow() &&
         a.verdict == b.verdict && a.reason == b.reason && a.note == b.note;
}

bool operator==(const AnnotationDocument& a, const AnnotationDocument& b) {
  return a.version == b.version && a.pointSpace == b.pointSpace && a.input == b.input &&
         a.graspsFile == b.graspsFile && a.pointCount == b.pointCount && a.grasps == b.grasps &&
         a.pointLabels == b.pointLabels;
}

std::string graspStorageProblem(const Grasp& grasp) {
  static const char* const kColumns[kGraspRowLength] = {
      "score", "width", "height", "depth", "r00", "r01", "r02", "r10",      "r11",
      "r12",   "r20",   "r21",    "r22",   "tx",  "ty",  "tz",  "object_id"};
  const auto row = grasp.toRow();
  for (int i = 0; i < kGraspRowLength; ++i)
    if (!std::isfinite(row[i])) return std::string("its ") + kColumns[i] + " is not finite";
  const Eigen::Matrix3d& r = grasp.rotation;
  const double ortho = (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  const double det = r.determinant();
  if (ortho > kRotationTolerance || std::fabs(det - 1.0) > kRotationTolerance) {
    std::ostringstream os;
    os << "its rotation is not a rotation matrix (max |R^T R - I| = " << ortho << ", det = " << det
       << ")";
    return os.str();
  }
  return {};
}

AnnotationSession::AnnotationSession(AnnotationDocument document) : doc_(std::move(document)) {
  if (!doc_.pointLabels.empty() && doc_.pointLabels.size() != doc_.pointCount)
    throw Error("annotation document has " + std::to_string(doc_.pointLabels.size()) +
                " point labels for " + std::to_string(doc_.pointCount) + " points");
  for (PointLabel l : doc_.pointLabels)
    if (static_cast<std::uint8_t>(l) > kMaxPointLabel)
      throw Error("annotation document has point label " + std::to_string(static_cast<int>(l)) +
                  ", which does not exist");
  for (const auto& [index, a] : doc_.grasps) {
    const std::string problem = graspStorageProblem(a.grasp);
    if (!problem.empty())
      throw Error("annotated grasp " + std::to_string(index) + " cannot be stored: " + problem);
  }
  bumpRevision();
}

void AnnotationSession::bumpRevision() {
  revision_ = ++revisionCounter;
}

void AnnotationSession::record(Command command) {
  apply(command, true);
  undo_.push_back(std::move(command));
  redo_.clear();
}

bool AnnotationSession::setGraspVerdict(std::size_t index, const Grasp& grasp, GraspVerdict verdict,
                                        BadReason reason, std::string note) {
  const std::string problem = graspStorageProblem(grasp);
  if (!problem.empty())
    throw Error("grasp " + std::to_string(index) + " cannot be annotated: " + problem);
  GraspEdit edit;
  edit.index = index;
  if (const auto it = doc_.grasps.find(index); it != doc_.grasps.end()) edit.before = it->second;
  edit.after = GraspAnnotation{index, grasp, verdict, reason, std::move(note)};
  if (edit.before == edit.after) return false;
  record(std::move(edit));
  return true;
}

bool AnnotationSession::clearGrasp(std::size_t index) {
  const auto it = doc_.grasps.find(index);
  if (it == doc_.grasps.end()) return false;
  record(GraspEdit{index, it->second, std::nullopt});
  return true;
}

bool AnnotationSession::paintPoints(const std::vector<std::size_t>& indices, PointLabel label) {
  if (static_cast<std::uint8_t>(label) > kMaxPointLabel)
    throw Error("point label " + std::to_string(static_cast<int>(label)) + " does not exist");
  for (std::size_t i : indices)
    if (i >= doc_.pointCount)
      throw Error("point index " + std::to_string(i) + " is beyond the cloud's " +
                  std::to_string(doc_.pointCount) + " points");
  // Sorted and unique, so each touched point's previous label is recorded exactly once.
  std::vector<std::size_t> sorted(indices);
  std::sort(sorted.begin(), sorted.end());
  sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());

  PaintStroke stroke;
  stroke.label = label;
  stroke.allocatedLabels = doc_.pointLabels.empty();
  for (std::size_t i : sorted) {
    const PointLabel previous =
        stroke.allocatedLabels ? PointLabel::Unlabelled : doc_.pointLabels[i];
    if (previous == label) continue;
    stroke.points.push_back(i);
    stroke.before.push_back(previous);
  }
  if (stroke.points.empty()) return false;
  record(std::move(stroke));
  return true;
}

void AnnotationSession::apply(const Command& command, bool forward) {
  if (const auto* edit = std::get_if<GraspEdit>(&command)) {
    const auto& state = forward ? edit->after : edit->before;
    if (state)
      doc_.grasps[edit->index] = *state;
    else
      doc_.grasps.erase(edit->index);
  } else {
    const auto& stroke = std::get<PaintStroke>(command);
    if (forward) {
      if (stroke.allocatedLabels) doc_.pointLabels.assign(doc_.pointCount, PointLabel::Unlabelled);
      for (std::size_t i : stroke.points)
        doc_.pointLabels[i] = stroke.label;
    } else if (stroke.allocatedLabels) {
      // Before this stroke nothing was painted at all.
      doc_.pointLabels.clear();
      doc_.pointLabels.shrink_to_fit();
    } else {
      for (std::size_t k = 0; k < stroke.points.size(); ++k)
        doc_.pointLabels[stroke.points[k]] = stroke.before[k];
    }
  }
  bumpRevision();
}

bool AnnotationSession::undo() {
  if (undo_.empty()) return false;
  Command command = std::move(undo_.back());
  undo_.pop_back();
  apply(command, false);
  redo_.push_back(std::move(command));
  return true;
}

bool AnnotationSession::redo() {
  if (redo_.empty()) return false;
  Command command = std::move(redo_.back());
  redo_.pop_back();
  apply(command, true);
  undo_.push_back(std::move(command));
  return true;
}

}  // namespace graspscope
