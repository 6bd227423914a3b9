// graspscope: app/controller/viewer_annotations.cpp — the window's annotations: the sidecar it
// autosaves after every edit, brush strokes, verdicts, undo/redo and exports.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <filesystem>

#include "app/controller/viewer_controller.h"
#include "engine/core/error.h"
#include "engine/core/log.h"
#include "engine/interaction/picking.h"

namespace graspscope::app {
namespace fs = std::filesystem;

void ViewerController::loadAnnotations() {
  flushAnnotationsOrRescue();
  annotations_.reset();
  autosaver_.reset();
  const std::string path = session_->annotationPath();
  model_.annotation = {};
  model_.annotation.sidecar = path;
  if (path.empty()) {
    model_.annotation.lastError = "no sidecar for a builtin input: pass --annotations FILE.json";
    return;
  }
  // The session read the sidecar of this very frame (bound to its pixels, a damaged file set
  // aside), so nothing of the frame shown before can leak into it.
  if (!session_->annotations()) {
    model_.annotation.lastError = "no annotations for this input";
    return;
  }
  AnnotationDocument doc = *session_->annotations();
  if (!session_->annotationWarning().empty()) {
    model_.annotation.lastError = session_->annotationWarning();
    model_.status = session_->annotationWarning();
  }
  annotations_ = std::make_unique<AnnotationSession>(std::move(doc));
  autosaver_ = std::make_unique<io::Autosaver>(path);
  autosaver_->markSaved(*annotations_);
}

void ViewerController::flushAnnotations() {
  if (!annotations_ || !autosaver_) return;
  try {
    if (autosaver_->saveIfChanged(*annotations_)) model_.annotation.lastError.clear();
    model_.annotation.saved = true;
  } catch (const Error& e) {
    // The edit stays in memory and the next edit retries; the old sidecar is intact.
    model_.annotation.saved = false;
    model_.annotation.lastError = e.what();
    fail(std::string("annotations not saved: ") + e.what());
  }
}

namespace {

/// A per-user place for annotations whose sidecar cannot be written.
std::string rescueSidecarPath(const std::string& sidecar) {
  const char* state = std::getenv("XDG_STATE_HOME");
  const char* home = std::getenv("HOME");
  fs::path dir = state && *state ? fs::path(state)
                 : home && *home ? fs::path(home) / ".local" / "state"
                                 : fs::temp_directory_path();
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &tm);
  // A dataset sidecar is scene_XXXX/<camera>/graspscope_annotations/NNNN.json: name it by all
  // of that, so rescues of two frames or cameras in one second do not meet.
  std::string stem;
  fs::path p = fs::path(sidecar).replace_extension();
  for (int k = 0; k < 4 && !p.filename().empty(); ++k, p = p.parent_path())
    stem = p.filename().string() + (stem.empty() ? "" : "_" + stem);
  const fs::path base = dir / "graspscope" / "unsaved" / (stem + "-" + stamp);
  fs::path out = base.string() + ".json";
  std::error_code ec;
  for (int k = 2; fs::exists(out, ec); ++k)
    out = base.string() + "-" + std::to_string(k) + ".json";
  return out.string();
}

}  // namespace

bool ViewerController::flushAnnotationsOrRescue() {
  flushAnnotations();
  if (!annotations_ || model_.annotation.saved) return true;
  // The sidecar's folder refuses the save (read-only, full, gone): the edits are about to be
  // dropped with the frame or the process, so keep them where the user's own state lives.
  const std::string rescue = options_.rescueAnnotationsTo.empty()
                                 ? rescueSidecarPath(model_.annotation.sidecar)
                                 : options_.rescueAnnotationsTo;
  try {
    std::error_code ec;
    fs::create_directories(fs::path(rescue).parent_path(), ec);
    io::saveAnnotations(rescue, annotations_->document());
    rescuedTo_ = rescue;
    const std::string note = "annotations could not be saved to " + model_.annotation.sidecar +
                             " (" + model_.annotation.lastError + "); they were saved to " +
                             rescue + " instead";
    Log::warn(note);
    model_.status = note;
    autosaver_->markSaved(*annotations_);
    return true;
  } catch (const Error& e) {
    Log::warn("annotations were NOT saved: " + model_.annotation.lastError +
              "; the rescue copy failed too: " + e.what());
    return false;
  }
}

void ViewerController::editAnnotations(const std::function<bool(AnnotationSession&)>& edit) {
  if (!annotations_) {
    fail(model_.annotation.lastError.empty() ? "annotations are off for this input"
                                             : model_.annotation.lastError);
    return;
  }
  try {
    if (!edit(*annotations_)) return;
  } catch (const Error& e) {
    fail(e.what());
    return;
  }
  flushAnnotations();
  syncAnnotationField();
  refreshModel();
}

void ViewerController::syncAnnotationField() {
  if (!annotations_ || !session_->cloud().field(kAnnotationField)) return;
  session_->setAnnotationField(annotations_->document().pointLabels);
  annotationFieldStale_ = true;
  if (composed_.color == kAnnotationField)
    composed_.pointSize = -1;  // the legend's categories may change
}

void ViewerController::paintAt(const Eigen::Vector2d& pixel) {
  if (!annotations_) return;
  const auto& visible = picture().visibility;
  const auto points = pointsInBrush(session_->cloud().positions, view(), pixel, model_.brushRadius,
                                    visible.empty() ? nullptr : &visible);
  if (points.empty()) return;
  stroke_.insert(stroke_.end(), points.begin(), points.end());
  // The stroke shows over whatever colouring is on (the field preview below only shows in the
  // annotation colouring).
  const auto& positions = session_->cloud().positions;
  if (strokeMask_.size() != positions.size()) strokeMask_.assign(positions.size(), 0);
  for (std::size_t i : points) {
    if (strokeMask_[i]) continue;  // each point once, however often the brush passes
    strokeMask_[i] = 1;
    strokeOverlay_.positions.push_back(positions[i]);
    strokeOverlay_.values.push_back(static_cast<float>(model_.brushLabel));
  }
  strokeStyle_.colormap = ColormapId::Categorical;
  strokeStyle_.pointSize = std::max(3.f, picture().points.style.pointSize + 2.f);
  strokeStyle_.legend.reset();
  strokeOverlayStale_ = true;
  // Preview the stroke in the field; the document changes once, on release (one undo step).
  const ScalarField* f = session_->cloud().field(kAnnotationField);
  if (!f) return;
  ScalarField preview = *f;
  for (std::size_t i : points)
    preview.values[i] = static_cast<float>(model_.brushLabel);
  session_->cloud().setField(std::move(preview));
  annotationFieldStale_ = true;
}

void ViewerController::paintAlong(const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
  const double step = std::max(1.0, 0.5 * static_cast<double>(model_.brushRadius));
  const double length = (to - from).norm();
  if (!std::isfinite(length)) return;
  // A move is at most a window across; more steps than that paint nothing new.
  const int steps = static_cast<int>(std::clamp(std::ceil(length / step), 1.0, 4096.0));
  for (int k = 1; k <= steps; ++k)
    paintAt(from + (to - from) * (static_cast<double>(k) / steps));
}

void ViewerController::endStroke() {
  if (!strokeOverlay_.positions.empty()) {
    strokeOverlay_ = {};
    strokeMask_.clear();
    pending_.overlay = true;  // the picture's own overlay again
  }
  if (stroke_.empty()) return;
  std::vector<std::size_t> stroke;
  stroke.swap(stroke_);
  for (std::size_t& i : stroke)  // shown points → the frame's pixels (or the cloud's points)
    i = session_->annotationIndexOf(i);
  // A drag covers most points several times: count each once, as the panel does.
  std::sort(stroke.begin(), stroke.end());
  stroke.erase(std::unique(stroke.begin(), stroke.end()), stroke.end());
  const PointLabel label = model_.brushLabel;
  editAnnotations([&](AnnotationSession& a) { return a.paintPoints(stroke, label); });
  syncAnnotationField();  // also when the stroke changed nothing: drop the preview
  model_.status = "painted " + std::to_string(stroke.size()) + " points " + pointLabelName(label);
}

void ViewerController::exportAnnotations(bool grasps) {
  if (!annotations_) return fail("annotations are off for this input");
  const std::string base =
      model_.annotation.sidecar.substr(0, model_.annotation.sidecar.rfind(".json"));
  const std::string path = base + (grasps ? "_accepted_grasps.npy" : "_point_labels.npy");
  try {
    if (grasps) {
      io::exportAcceptedGrasps(annotations_->document(), path);
    } else {
      // A frame's labels are its depth image: (H, W), as the README promises.
      std::vector<std::size_t> shape;
      const auto& frame = session_->input().frame;
      if (annotations_->document().pointSpace == AnnotationPointSpace::FramePixels && frame)
        shape = {static_cast<std::size_t>(frame->height), static_cast<std::size_t>(frame->width)};
      io::exportPointLabels(annotations_->document(), path, shape);
    }
    model_.status = "wrote " + path;
    Log::info(model_.status);
  } catch (const Error& e) {
    fail(e.what());
  }
}

}  // namespace graspscope::app
