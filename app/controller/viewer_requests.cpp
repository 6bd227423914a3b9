// graspscope: app/controller/viewer_requests.cpp — what the panels asked for, the replay file,
// frame navigation, and the model the panels show.
#include <algorithm>

#include <nlohmann/json.hpp>

#include "app/controller/viewer_controller.h"
#include "engine/core/error.h"
#include "engine/core/log.h"
#include "io/dataset/graspnet_layout.h"
#include "io/formats/atomic_file.h"

namespace graspscope::app {

void ViewerController::carryOutRequests() {
  ViewerRequests r = std::move(model_.requests);
  model_.requests = {};
  if (r.resetCamera) restoreOpeningView();
  if (r.sensorView) sensorCamera();
  if (r.orbitView) orbitCamera();
  if (r.saveView) {
    const std::string name = model_.savedViews.unusedName();
    model_.savedViews.add(name, view());
    model_.status = "saved the camera as '" + name + "'";
  }
  if (r.saveViewFile) saveView(*r.saveViewFile);
  if (r.restoreView) {
    if (const ViewSpec* v = model_.savedViews.find(*r.restoreView))
      camera_ = CameraController::fromViewSpec(resizeView(*v, camera_.width, camera_.height),
                                               camera_.worldUp);
  }
  if (r.screenshot) screenshot_ = r.screenshotFile.value_or("graspscope_window.png");
  if (r.frame || r.camera)
    switchFrame(r.frame.value_or(session_->frame()), r.camera.value_or(session_->camera()));
  if (r.inspectGrasp) inspectGraspRow(*r.inspectGrasp);
  if (r.inspectPoint) {
    if (*r.inspectPoint < session_->cloud().size())
      inspectPoint(*r.inspectPoint);
    else
      fail("there is no point " + std::to_string(*r.inspectPoint) + " (the cloud has " +
           std::to_string(session_->cloud().size()) + ")");
  }
  if (r.chooseView) chooseView(*r.chooseView);
  if (r.clearSelection) {
    model_.settings.landscapeAt.reset();
    model_.settings.inspectGrasp.reset();
    model_.seed.reset();
    model_.grasp.reset();
  }
  const bool comparing = session_->comparedFrom() != std::string::npos;
  if ((r.annotateGrasp || r.clearGraspAnnotation) && model_.grasp && comparing) {
    // Rows here are A's and B's together; a sidecar keyed by them would point at other grasps
    // once the window shows one run again.
    model_.status = "grasp verdicts are not kept while two runs are compared (--compare)";
  } else if (r.annotateGrasp && model_.grasp) {
    const GraspAnnotation a = *r.annotateGrasp;
    const std::size_t row = model_.grasp->index;
    const Grasp g = session_->grasps()[row];
    editAnnotations([&](AnnotationSession& s) {
      return s.setGraspVerdict(row, g, a.verdict, a.reason, a.note);
    });
  }
  if (r.clearGraspAnnotation && model_.grasp && !comparing) {
    const std::size_t row = model_.grasp->index;
    editAnnotations([&](AnnotationSession& s) { return s.clearGrasp(row); });
  }
  if (r.paintStroke && !r.paintStroke->pixels.empty()) {
    if (!annotations_) {
      fail("annotations are off for this input");
    } else {
      endStroke();
      model_.brushLabel = r.paintStroke->label;
      model_.brushRadius = r.paintStroke->radius;
      const std::vector<Eigen::Vector2d>& px = r.paintStroke->pixels;
      paintAt(px.front());
      for (std::size_t i = 1; i < px.size(); ++i)
        paintAlong(px[i - 1], px[i]);
      endStroke();
    }
  }
  if (r.undo) editAnnotations([](AnnotationSession& s) { return s.undo(); });
  if (r.redo) editAnnotations([](AnnotationSession& s) { return s.redo(); });
  if (r.exportGrasps) exportAnnotations(true);
  if (r.exportPointLabels) exportAnnotations(false);
  if (r.quit) quit_ = true;
}

void ViewerController::switchFrame(int frame, const std::string& camera) {
  if (!session_->isDataset()) return fail("frame navigation needs a dataset root input");
  const int count = session_->frameCount();
  if (camera == session_->camera() && (frame < 0 || frame >= count))
    return fail("frame " + std::to_string(frame) + " is outside 0.." + std::to_string(count - 1));
  endStroke();  // a stroke belongs to the frame it was painted on
  pressed_.reset();
  const std::string rescuedBefore = rescuedTo_;
  if (!flushAnnotationsOrRescue())
    return fail("the annotations of this frame could not be saved anywhere: staying on it");
  const std::string rescued = rescuedTo_ != rescuedBefore ? rescuedTo_ : "";
  const bool atOpeningView = isAtOpeningView();
  try {
    session_->loadFrame(frame, camera);
  } catch (const Error& e) {
    fail(e.what());  // the session is back on the frame it showed
  }
  composer_->invalidate();
  model_.seed.reset();
  model_.grasp.reset();
  model_.hover.reset();
  model_.settings.landscapeAt.reset();
  model_.settings.inspectGrasp.reset();
  if (sensorView() || atOpeningView) {
    sensorCamera();       // the other camera has other intrinsics
    if (atOpeningView) {  // and is refitted between the panels like the opening view
      openingFitted_ = false;
      openingCameraName_ = session_->camera();
    }
  }
  try {
    loadAnnotations();
  } catch (const Error& e) {
    fail(e.what());
  }
  composed_.pointSize = -1;  // recompose on the new cloud
  model_.status = "frame " + std::to_string(session_->frame()) + " (" + session_->camera() + ")";
  // Grasps belong to a frame: say so when this frame shows none although --grasps was given.
  if (!session_->graspsNotice().empty()) model_.status += ": " + session_->graspsNotice();
  if (!session_->annotationWarning().empty()) model_.status += ": " + session_->annotationWarning();
  if (!rescued.empty())
    model_.status += "; the previous frame's annotations were saved to " + rescued;
}

void ViewerController::saveLayout(const std::string& path) {
  nlohmann::json j;
  const auto rect = [](const PanelRect& r) { return nlohmann::json{r.x, r.y, r.width, r.height}; };
  // Panels and legends in framebuffer pixels, buttons in window coordinates (X events').
  j["panels"] = nlohmann::json::array();
  for (const PanelRect& r : model_.panels)
    j["panels"].push_back({{"name", r.name}, {"rect", rect(r)}, {"scrolls", r.scrolls}});
  j["legends"] = nlohmann::json::array();
  for (const PanelRect& r : model_.legends)
    j["legends"].push_back(rect(r));
  j["buttons"] = nlohmann::json::object();
  for (const auto& [name, r] : model_.buttons)
    j["buttons"][name] = rect(r);
  try {
    io::writeFileAtomic(path, j.dump(1));
    Log::info("wrote the panel layout to " + path);
  } catch (const Error& e) {
    fail(e.what());
  }
}

std::optional<InputEvent> ViewerController::scriptedInput() {
  if (replayEvents_.empty() || screenshot_) return std::nullopt;
  InputEvent e = replayEvents_.front();
  replayEvents_.pop_front();
  return e;
}

void ViewerController::playReplay() {
  if (screenshot_) return;  // wait until the window has taken it
  if (waitFrames_ > 0) {
    --waitFrames_;
    return;
  }
  if (!replayEvents_.empty()) return;  // the window is still feeding them (scriptedInput)
  if (replay_.empty()) return;
  const io::ReplayAction a = std::move(replay_.front());
  replay_.pop_front();
  using K = io::ReplayAction::Kind;
  Log::info("replay " + a.where);
  switch (a.kind) {
    case K::Events:
      replayEvents_.assign(a.events.begin(), a.events.end());
      break;
    case K::Set:
      a.display.applyTo(model_.settings);
      // A selected grasp opens its inspector, as a click on it does.
      if (const auto row = a.display.get(&PictureSettings::inspectGrasp)) inspectGraspRow(*row);
      break;
    case K::Tool:
      model_.tool = a.paint ? ClickTool::Paint : ClickTool::Inspect;
      if (a.paint) model_.brushLabel = a.label;
      if (a.radius > 0) model_.brushRadius = a.radius;
      break;
    case K::Verdict:
      if (!model_.grasp) {
        fail(a.where + ": no grasp is inspected, so there is nothing to judge");
      } else {
        GraspAnnotation g;
        g.verdict = a.verdict;
        g.reason = a.reason;
        g.note = a.text;
        model_.requests.annotateGrasp = g;
      }
      break;
    case K::ChooseView:
      model_.requests.chooseView = a.number;
      break;
    case K::Frame:
      model_.requests.frame = a.number;
      break;
    case K::Camera:
      model_.requests.camera = a.text;
      break;
    case K::Navigation:
      model_.navigation = a.navigation;
      break;
    case K::Ui:
      model_.showUi = a.flag;
      break;
    case K::SaveView:
      model_.requests.saveViewFile = a.text;
      break;
    case K::Screenshot:
      model_.requests.screenshot = true;
      model_.requests.screenshotFile = a.text;
      waitFrames_ = 1;  // let the settings of earlier actions reach the picture first
      break;
    case K::SaveLayout:
      saveLayout(a.text);
      break;
    case K::ExportGrasps:
      model_.requests.exportGrasps = true;
      break;
    case K::ExportLabels:
      model_.requests.exportPointLabels = true;
      break;
    case K::Wait:
      waitFrames_ = a.number;
      break;
    case K::Quit:
      model_.requests.quit = true;
      break;
  }
}

void ViewerController::refreshModel() {
  const PointCloud& cloud = session_->cloud();
  const bool dataset = session_->isDataset();
  const auto& bundle = session_->bundle();
  const bool pred = cloud.field("graspness_pred") != nullptr;
  model_.fields.clear();
  const auto offer = [&](std::string name, std::string label, bool available, std::string why) {
    model_.fields.push_back(
        {std::move(name), std::move(label), available, available ? "" : std::move(why)});
  };
  offer("rgb", "RGB", cloud.hasColors(), "the input has no colours");
  offer("depth", "depth", cloud.field("depth") != nullptr, "the input is not an RGB-D frame");
  offer("height", "height above table", cloud.field("height") != nullptr, "no height field");
  offer("label", "object id", cloud.field("label") != nullptr, "no label image");
  offer("graspness", "GT graspness", cloud.field("graspness") || dataset,
        "needs a dataset frame (labels)");
  offer("graspness_pred", "predicted graspness", pred, "needs a bundle with graspness_score");
  offer("objectness", "objectness", cloud.field("objectness") != nullptr,
        "needs a bundle with objectness_score");
  offer("error", "error (pred - GT)", cloud.field("error") || (dataset && pred),
        "needs a bundle and a dataset frame");
  offer(kAnnotationField, "painted labels", cloud.field(kAnnotationField) != nullptr,
        "annotations are off");
  for (const auto& f : cloud.fields())
    if (std::none_of(model_.fields.begin(), model_.fields.end(),
                     [&](const FieldChoice& c) { return c.name == f.name; }))
      offer(f.name, f.name, true, "");

  const ResolvedPointStyle& ps = picture().points;
  model_.histogram.reset();
  model_.dataRange.reset();
  if (ps.field) {
    model_.dataRange = finiteRange(ps.field->values);
    if (!ps.field->categorical)
      model_.histogram = makeHistogram(ps.field->values, ps.range, 64, &picture().visibility);
  }
  model_.resolvedColor = ps.style.source == ColorSource::Rgb ? "rgb" : ps.style.field;
  model_.resolvedRange = ps.range;
  model_.resolvedPointSize = ps.style.pointSize;

  const GraspSelection& sel = picture().selection;
  model_.graspsInput = sel.input;
  model_.graspsAfterNms = sel.afterNms;
  model_.graspsAfterCollision = sel.afterCollision;
  model_.graspList.clear();
  const AnnotationDocument* doc = annotations_ ? &annotations_->document() : nullptr;
  for (std::size_t k = 0; k < sel.indices.size(); ++k) {
    const Grasp& g = session_->grasps()[sel.indices[k]];
    GraspListEntry e;
    e.index = sel.indices[k];
    e.score = static_cast<float>(g.score);
    e.width = static_cast<float>(g.width);
    e.depth = static_cast<float>(g.depth);
    e.objectId = static_cast<int>(g.objectId);
    e.flagged = k < sel.flagged.size() && sel.flagged[k];
    if (doc)
      if (auto it = doc->grasps.find(e.index); it != doc->grasps.end())
        e.verdict = it->second.verdict;
    if (!session_->verdicts().empty()) {
      const VerdictCategory c = verdictCategory(session_->verdicts()[e.index]);
      e.evalCategory = static_cast<int>(c);
      e.evalName = verdictCategoryName(c);
    }
    if (const std::size_t fromB = session_->comparedFrom(); fromB != std::string::npos) {
      e.run = e.index < fromB ? 'A' : 'B';
      e.runRow = e.index < fromB ? e.index : e.index - fromB;
      e.change = session_->graspChanges()[e.index];
      if (const long partner = session_->comparePartners()[e.index]; partner >= 0) {
        const VerdictCategory c =
            verdictCategory(session_->verdicts()[static_cast<std::size_t>(partner)]);
        e.partnerCategory = static_cast<int>(c);
        e.partnerName = verdictCategoryName(c);
      }
    }
    model_.graspList.push_back(e);
  }
  model_.grasps = session_->grasps().size();
  model_.graspsNotice = session_->graspsNotice();

  AnnotationStatus& a = model_.annotation;
  a.current.reset();
  a.good = a.bad = a.paintedPoints = 0;
  a.canUndo = annotations_ && annotations_->canUndo();
  a.canRedo = annotations_ && annotations_->canRedo();
  if (doc) {
    for (const auto& [i, g] : doc->grasps) {
      a.good += g.verdict == GraspVerdict::Good;
      a.bad += g.verdict == GraspVerdict::Bad;
    }
    for (PointLabel l : doc->pointLabels)
      a.paintedPoints += l != PointLabel::Unlabelled;
    if (model_.grasp)
      if (auto it = doc->grasps.find(model_.grasp->index); it != doc->grasps.end())
        a.current = it->second;
  }

  model_.dataset = dataset;
  model_.frame = session_->frame();
  model_.frameCount = session_->frameCount();
  model_.camera = session_->camera();
  model_.cameras.clear();
  if (dataset) model_.cameras = {"kinect", "realsense"};
  model_.hasBundle = bundle.has_value();
  model_.hasVerdicts = !session_->verdicts().empty();
  model_.comparing = session_->comparedFrom() != std::string::npos;

  model_.points = cloud.size();
}

}  // namespace graspscope::app
