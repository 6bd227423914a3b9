// graspscope: app/controller/viewer_controller.cpp — construction, the frame cycle, camera and
// mouse.
#include "app/controller/viewer_controller.h"

#include <algorithm>
#include <cmath>

#include "engine/camera/view_fit.h"
#include "engine/core/error.h"
#include "engine/core/log.h"
#include "engine/interaction/picking.h"
#include "engine/scene/level_of_detail.h"
#include "io/formats/png_io.h"
#include "io/formats/view_spec_json.h"
#include "viewer/picture_renderer.h"
#include "viewer/render/backend.h"
#include "viewer/render/renderer.h"

namespace graspscope::app {
namespace {

constexpr double kClickSlopPx = 3.0;  // a press that moves less than this is a click
constexpr double kDoubleClickSeconds = 0.35;
constexpr double kPickRadiusPx = 5.0;

}  // namespace

ViewerController::ViewerController(ViewerOptions options) : options_(std::move(options)) {
  if (options_.view && options_.view->frame) {
    options_.session.input.scene = options_.view->frame->scene;
    options_.session.input.frame = options_.view->frame->frame;
    options_.session.input.camera = options_.view->frame->camera;
  }
  model_.settings = options_.settings;
  model_.zUp = options_.zUp;
  if (options_.view) options_.view->display.applyTo(model_.settings);
  options_.session.groundTruthGraspness =
      model_.settings.color == "graspness" || model_.settings.color == "error";
  options_.session.editsAnnotations = true;  // the window saves over a damaged sidecar
  session_ = std::make_unique<SceneSession>(options_.session);
  composer_ = std::make_unique<PictureComposer>(*session_, options_.gripper);
  if (options_.view) {
    const ViewSpec v = resizeView(options_.view->camera, options_.width, options_.height);
    camera_ = CameraController::fromViewSpec(v, worldUp());
  } else if (session_->input().frame) {
    sensorCamera();
  } else {
    orbitCamera();
  }
  camera_ = camera_.resize(options_.width, options_.height);
  openingCamera_ = camera_;
  openedInSensorView_ = sensorView();
  openingCameraName_ = session_->camera();
  replay_.assign(options_.replay.begin(), options_.replay.end());
  model_.title = options_.session.input.input;
  loadAnnotations();
  recompose();
  // A view saved with a grasp selected opens with that grasp's inspector.
  if (model_.settings.inspectGrasp && *model_.settings.inspectGrasp < session_->grasps().size())
    inspectGraspRow(*model_.settings.inspectGrasp);
  if (!session_->graspsNotice().empty()) model_.status = session_->graspsNotice();
}

ViewerController::~ViewerController() {
  try {
    flushAnnotationsOrRescue();
  } catch (const std::exception& e) {
    Log::warn(std::string("annotations were not saved: ") + e.what());
  }
}

// --- frame cycle -------------------------------------------------------------------------

void ViewerController::fitOpeningViewBetweenPanels() {
  if (openingFitted_ || !openedInSensorView_ || !model_.showUi || model_.panels.empty()) return;
  openingFitted_ = true;
  if (!sensorView()) return;  // the user moved the camera first: leave it
  // The room between the left and the right column (framebuffer pixels).
  const float w = static_cast<float>(camera_.width);
  PixelRect room{0, 0, w, static_cast<float>(camera_.height)};
  for (const PanelRect& p : model_.panels) {
    if (p.x + 0.5f * p.width < 0.5f * w)
      room.x0 = std::max(room.x0, p.x + p.width);
    else
      room.x1 = std::min(room.x1, p.x);
  }
  if (room.x1 - room.x0 < 0.3f * w) return;  // no room worth framing in
  std::vector<Eigen::Vector3d> content;
  const PointCloud& cloud = session_->cloud();
  const std::vector<std::uint8_t> objects = session_->foregroundMask();
  const std::size_t step = std::max<std::size_t>(1, cloud.size() / 50000);
  for (std::size_t i = 0; i < cloud.size(); i += step)
    if (objects[i]) content.push_back(cloud.positions[i].cast<double>());
  if (content.size() < 2) return;
  const ViewSpec fitted = fitViewToContent(view(), content, room);
  // Only ever zoom out or shift: a sensor view that already shows the objects between the
  // panels stays as it is.
  if (fitted.intrinsics && view().intrinsics && fitted.intrinsics->fx > view().intrinsics->fx)
    return;
  camera_ = CameraController::fromViewSpec(fitted, worldUp());
  openingCamera_ = camera_;
  composed_.pointSize = -1;  // the automatic point size follows the new zoom
}

bool ViewerController::isAtOpeningView() const {
  return openingFitted_ &&
         openingCamera_.resize(camera_.width, camera_.height).toViewSpec() == view();
}

void ViewerController::update() {
  playReplay();
  fitOpeningViewBetweenPanels();
  carryOutRequests();
  followDefaultColormap();
  if (!(model_.settings == composed_)) recompose();
  composer_->followView(view());
  // Level of detail while the camera moves: the frame after it stops (and every screenshot)
  // draws every point again.
  const bool moving = previousView_ && !(*previousView_ == view());
  previousView_ = view();
  const std::size_t budget = options_.interactivePointBudget, n = session_->cloud().size();
  if (movingBudget_ == 0 || movingBudget_ > budget) movingBudget_ = budget;
  // The previous frame's time says what its level of detail cost (only if it was moving too).
  if (moving && wasMoving_ && budget > 0 && options_.interactiveFrameMs > 0)
    movingBudget_ =
        nextPointBudget(movingBudget_, n, model_.frameMs,
                        {std::min<std::size_t>(4000, budget), budget, options_.interactiveFrameMs});
  wasMoving_ = moving;
  pointStride_ = moving && budget > 0 && !screenshot_ ? pointStrideFor(n, movingBudget_) : 1;
  model_.pointStride = pointStride_;
  model_.cameraRotation = camera_.orientation.toRotationMatrix();
  model_.viewWidth = camera_.width;
  model_.viewHeight = camera_.height;
}

void ViewerController::followDefaultColormap() {
  // A colormap nobody chose follows the colouring (coolwarm for error, viridis back after it);
  // one the user picked stays.
  PictureSettings& s = model_.settings;
  if (s.color != composed_.color && s.colormap == composed_.colormap &&
      composed_.colormap == defaultColormapFor(composed_.color))
    s.colormap = defaultColormapFor(s.color);
}

void ViewerController::recompose() {
  try {
    const PictureChanges c = composer_->update(model_.settings, view(), sensorView());
    pending_.grasps |= c.grasps;
    pending_.visibility |= c.visibility;
    pending_.overlay |= c.overlay;
    composed_ = model_.settings;
    composedOnce_ = true;
    ++sceneRevision_;
  } catch (const Error& e) {
    if (!composedOnce_) throw;  // a bad --color before the window opens: the verb fails
    fail(e.what());
    model_.settings = composed_;
  }
  refreshModel();
}

void ViewerController::draw(PictureRenderer& renderer) {
  const SceneKey key{
      view(),       pointStride_, sceneRevision_, model_.legendArea, model_.legendTextScale,
      model_.showUi};
  const bool uploads = uploadedGeneration_ != session_->generation() || annotationFieldStale_ ||
                       pending_.grasps || pending_.visibility || pending_.overlay ||
                       strokeOverlayStale_;
  // At rest nothing of the scene changed: show its cached image (a copy, so screenshots stay
  // exact) instead of drawing every point again.
  if (!uploads && drawnScene_ == key && options_.cacheSceneAtRest &&
      renderer.backend().restoreCachedTarget(key.view.width, key.view.height))
    return;
  if (uploadedGeneration_ != session_->generation()) {
    renderer.setCloud(session_->cloud());
    uploadedGeneration_ = session_->generation();
    pending_ = {true, true, true};
  }
  if (annotationFieldStale_) {
    renderer.renderer().invalidateField(kAnnotationField);
    annotationFieldStale_ = false;
  }
  const bool overlayUploaded = pending_.overlay;
  uploadPicture(renderer, picture(), options_.gripper, &pending_);
  pending_ = {};
  const bool stroking = !strokeOverlay_.positions.empty();
  // Also after the picture's own overlay went up this frame: the stroke stays on top.
  if (stroking && (strokeOverlayStale_ || overlayUploaded)) renderer.setOverlay(strokeOverlay_, {});
  strokeOverlayStale_ = false;
  renderer.renderer().setPointStride(pointStride_);
  const Picture& p = picture();
  PictureStyle style = p.style;
  if (model_.legendArea && model_.showUi) {  // legends beside the panels, in their text size
    const PanelRect& a = *model_.legendArea;
    style.legendArea = PixelRect{a.x, a.y, a.x + a.width, a.y + a.height};
    style.legendTextScale = model_.legendTextScale;
  }
  renderer.draw(&p.points, style, view(), p.grasps ? &*p.grasps : nullptr,
                stroking ? &strokeStyle_ : p.overlayStyle());
  model_.legends.clear();
  for (const PixelRect& r : renderer.legendRects())
    model_.legends.push_back({r.x0, r.y0, r.x1 - r.x0, r.y1 - r.y0, "legend"});
  renderer.backend().cacheTarget();
  drawnScene_ = key;
}

void ViewerController::resize(int width, int height) {
  if (width <= 0 || height <= 0 || (width == camera_.width && height == camera_.height)) return;
  camera_ = camera_.resize(width, height);
  composed_.pointSize = -1;  // the automatic point size depends on the picture size
}

std::optional<std::string> ViewerController::screenshotWanted() {
  return screenshot_;
}

void ViewerController::screenshotTaken(const std::string& path, const ImageRgba8& pixels) {
  screenshot_.reset();
  try {
    io::writePng(path, pixels);
    model_.status = "wrote " + path;
    Log::info(model_.status);
  } catch (const Error& e) {
    fail(e.what());
  }
}

void ViewerController::fail(const std::string& message) {
  model_.status = message;
  Log::warn(message);
}

// --- views -------------------------------------------------------------------------------

Eigen::Vector3d ViewerController::worldUp() const {
  if (model_.zUp) return Eigen::Vector3d::UnitZ();
  return session_->cloud().frame.up.cast<double>().normalized();
}

bool ViewerController::sensorView() const {
  const auto& frame = session_->input().frame;
  if (!frame || !camera_.intrinsics) return false;
  const ViewSpec own =
      resizeView(graspscope::sensorView(frame->intrinsics), camera_.width, camera_.height);
  // The page of `graspscope serve` fits the sensor's picture into its own shape (fitView).
  const ViewSpec fitted =
      fitView(graspscope::sensorView(frame->intrinsics), camera_.width, camera_.height);
  return (own.intrinsics == camera_.intrinsics || fitted.intrinsics == camera_.intrinsics) &&
         camera_.eye().norm() < 1e-9;
}

void ViewerController::sensorCamera() {
  const auto& frame = session_->input().frame;
  if (!frame) {
    fail("this input has no sensor camera");
    return;
  }
  const OrientedBox box = session_->sceneBox();
  const double pivot = std::max(0.1, double(box.center.norm()));
  const int w = camera_.width, h = camera_.height;
  camera_ = CameraController::sensor(frame->intrinsics, worldUp(), pivot).resize(w, h);
}

void ViewerController::orbitCamera() {
  CameraController c = camera_;
  c.worldUp = worldUp();
  camera_ = c.reset(session_->sceneBox());
}

void ViewerController::restoreOpeningView() {
  if (openedInSensorView_ && session_->input().frame &&
      !(openingFitted_ && session_->camera() == openingCameraName_)) {
    sensorCamera();  // this frame's own sensor (the camera may have been switched since)
    return;
  }
  CameraController c = openingCamera_.resize(camera_.width, camera_.height);
  c.worldUp = worldUp();
  camera_ = c;
}

void ViewerController::zoom(double steps, const Eigen::Vector2d& pixel) {
  const OrientedBox box = session_->sceneBox();
  const double radius = std::max(1e-3, double(box.radius()));
  const ViewSpec v = view();
  const double tanHalfFov =
      v.intrinsics ? 0.5 * v.height / v.intrinsics->fy : std::tan(0.5 * v.fovYDeg * M_PI / 180);
  // Far limit: the scene's sphere still spans a third of the picture's height; never closer
  // than the opening view, which must stay reachable.
  const double far =
      std::max(3.0 * radius / std::max(tanHalfFov, 1e-3), openingCamera_.distance * 1.05);
  const double near = 0.01 * radius;
  const double wanted = camera_.distance * std::pow(kZoomFactorPerStep, steps);
  const double reached =
      std::clamp(wanted, std::min(near, camera_.distance), std::max(far, camera_.distance));
  const double allowed = std::log(reached / camera_.distance) / std::log(kZoomFactorPerStep);
  if (std::abs(allowed) > 1e-9) camera_ = camera_.zoomToCursor(allowed, pixel);
}

ViewerOptions viewerOptionsFor(const InputFlags& input, const PictureFlags& picture,
                               const std::string& viewFile, const GivenFlags& given, bool zUp) {
  ViewerOptions vo;
  if (!viewFile.empty()) vo.view = io::readViewState(viewFile);
  vo.settings = picture.settings(vo.view);
  // The settings now hold the view's display under the flags; the controller, which applies a
  // view's display over its settings, must not undo the flags with it.
  if (vo.view) vo.view->display = {};
  vo.session = picture.session(input, given, vo.view, vo.settings);
  if (!viewFile.empty()) vo.session.otherInputs.push_back(viewFile);
  vo.gripper = picture.grasps.gripper();
  vo.zUp = zUp;
  return vo;
}

void ViewerController::setView(const ViewSpec& view) {
  CameraController c = CameraController::fromViewSpec(view, worldUp());
  c.sceneRadius = 0;  // the client chose the depth range: keep it as given
  if (c.width != camera_.width || c.height != camera_.height)
    composed_.pointSize = -1;  // the automatic point size depends on the picture size
  camera_ = c;
  openingFitted_ = true;  // a client that places the camera owns the framing
}

ViewState ViewerController::viewState() const {
  ViewState s;
  s.camera = view();
  // The picture as drawn: the automatic choices made explicit, so `render --view` cannot
  // resolve them differently.
  PictureSettings drawn = composed_;
  drawn.pointSize = picture().points.style.pointSize;
  drawn.color =
      picture().points.style.source == ColorSource::Rgb ? "rgb" : picture().points.style.field;
  s.display = DisplayState::savedFrom(drawn);
  if (session_->isDataset())
    s.frame = FrameRef{session_->options().input.scene, session_->frame(), session_->camera()};
  return s;
}

void ViewerController::saveView(const std::string& path) {
  try {
    io::writeViewState(path, viewState());
    model_.status = "saved the view to " + path;
    Log::info(model_.status);
  } catch (const Error& e) {
    fail(e.what());
  }
}

// --- input -------------------------------------------------------------------------------

void ViewerController::handle(const InputEvent& e) {
  using K = InputEvent::Kind;
  switch (e.kind) {
    case K::Press:
      pressed_ = e.button;
      pressPixel_ = lastPixel_ = e.pixel;
      pressShift_ = e.shift;
      dragged_ = false;
      if (model_.tool == ClickTool::Paint && e.button == MouseButton::Left && !e.shift)
        paintAt(e.pixel);
      break;
    case K::Move:
      if (!pressed_) {
        hover(e.pixel);
        break;
      }
      if ((e.pixel - pressPixel_).norm() >= kClickSlopPx) dragged_ = true;
      if (dragged_) {
        const bool pan = *pressed_ != MouseButton::Left || pressShift_;
        if (model_.tool == ClickTool::Paint && !pan) {
          paintAlong(lastPixel_, e.pixel);
        } else if (pan) {
          camera_ = camera_.pan(e.pixel - lastPixel_);
        } else {
          camera_ = camera_.rotate(model_.navigation, lastPixel_, e.pixel);
        }
      }
      lastPixel_ = e.pixel;
      break;
    case K::Release:
      if (pressed_ && *pressed_ == e.button) {
        if (model_.tool == ClickTool::Paint && e.button == MouseButton::Left && !pressShift_) {
          endStroke();
        } else if (!dragged_ && e.button == MouseButton::Left) {
          click(e.pixel, e.time);
        }
        pressed_.reset();
      }
      break;
    case K::Scroll:
      zoom(e.scrollSteps, e.pixel);
      break;
    case K::Leave:
      model_.hover.reset();
      model_.cursor.reset();
      break;
    case K::Key:
      key(e.key);
      break;
  }
}

void ViewerController::click(const Eigen::Vector2d& pixel, double time) {
  const bool dbl = time - lastClickTime_ < kDoubleClickSeconds &&
                   (pixel - lastClickPixel_).norm() < 2 * kClickSlopPx;
  lastClickTime_ = dbl ? -10 : time;
  lastClickPixel_ = pixel;
  const ViewSpec v = view();
  const auto& visible = picture().visibility;
  if (dbl) {  // orbit the point under the cursor
    if (const auto p = pickPoint(session_->cloud().positions, v, pixel, kPickRadiusPx,
                                 visible.empty() ? nullptr : &visible))
      camera_ = camera_.orbitAround(session_->cloud().positions[p->index].cast<double>());
    return;
  }
  if (!picture().shownGrasps.empty()) {
    if (const auto g =
            pickGrasp(picture().shownGrasps, v, pixel, kPickRadiusPx, options_.gripper.drawing)) {
      inspectGraspRow(picture().selection.indices[*g]);
      return;
    }
  }
  if (const auto p = pickPoint(session_->cloud().positions, v, pixel, kPickRadiusPx,
                               visible.empty() ? nullptr : &visible))
    inspectPoint(p->index);
}

void ViewerController::hover(const Eigen::Vector2d& pixel) {
  const ViewSpec v = view();
  const auto& visible = picture().visibility;
  HoverInfo h;
  if (const auto p = pickPoint(session_->cloud().positions, v, pixel, kPickRadiusPx,
                               visible.empty() ? nullptr : &visible)) {
    h.point = p->index;
    h.position = session_->cloud().positions[p->index];
    for (const auto& f : session_->cloud().fields())
      h.values.emplace_back(f.name, f.values[p->index]);
  }
  if (!picture().shownGrasps.empty())
    if (const auto g =
            pickGrasp(picture().shownGrasps, v, pixel, kPickRadiusPx, options_.gripper.drawing))
      h.grasp = picture().selection.indices[*g];
  if (h.point || h.grasp) {
    model_.hover = std::move(h);
  } else {
    model_.hover.reset();
  }
  model_.cursor = pixel;
}

void ViewerController::key(ViewerKey k) {
  switch (k) {
    case ViewerKey::NextFrame:
      model_.requests.frame = session_->frame() + 1;
      break;
    case ViewerKey::PreviousFrame:
      model_.requests.frame = session_->frame() - 1;
      break;
    case ViewerKey::ResetCamera:
      restoreOpeningView();
      break;
    case ViewerKey::SensorView:
      sensorCamera();
      break;
    case ViewerKey::ToggleUi:
      model_.showUi = !model_.showUi;
      break;
    case ViewerKey::Undo:
      model_.requests.undo = true;
      break;
    case ViewerKey::Redo:
      model_.requests.redo = true;
      break;
    case ViewerKey::ToggleBrush:
      endStroke();  // a stroke in progress is committed, not left half-drawn
      pressed_.reset();
      model_.tool = model_.tool == ClickTool::Paint ? ClickTool::Inspect : ClickTool::Paint;
      break;
    case ViewerKey::ClearSelection:
      model_.requests.clearSelection = true;
      break;
    case ViewerKey::BrushGraspable:
      model_.brushLabel = PointLabel::Graspable;
      break;
    case ViewerKey::BrushNotGraspable:
      model_.brushLabel = PointLabel::NotGraspable;
      break;
    case ViewerKey::BrushIgnore:
      model_.brushLabel = PointLabel::Ignore;
      break;
    case ViewerKey::BrushErase:
      model_.brushLabel = PointLabel::Unlabelled;
      break;
    case ViewerKey::VerdictGood:
    case ViewerKey::VerdictBad:
      if (model_.grasp) {
        GraspAnnotation a;
        a.verdict = k == ViewerKey::VerdictGood ? GraspVerdict::Good : GraspVerdict::Bad;
        a.reason = k == ViewerKey::VerdictGood ? BadReason::None : BadReason::Other;
        model_.requests.annotateGrasp = a;
      }
      break;
    case ViewerKey::Quit:
      model_.requests.quit = true;
      break;
    case ViewerKey::Snap:  // annotate-scene's keys: nothing to pose here
    case ViewerKey::DeleteObject:
    case ViewerKey::WriteScene:
    case ViewerKey::NextObject:
    case ViewerKey::None:
      break;
  }
}

}  // namespace graspscope::app
