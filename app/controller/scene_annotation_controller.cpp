// graspscope: app/controller/scene_annotation_controller.cpp
#include "app/controller/scene_annotation_controller.h"

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "app/session/scene_annotation_script.h"
#include "engine/camera/view_spec.h"
#include "engine/core/error.h"
#include "engine/core/log.h"
#include "engine/geometry/ray_caster.h"
#include "io/formats/atomic_file.h"
#include "io/formats/json_text.h"
#include "io/formats/png_io.h"
#include "io/formats/replay_script.h"
#include "viewer/picture_renderer.h"

namespace graspscope::app {
namespace {

// A viewer replay action (click, drag, key, ...) parsed by the viewer's own reader.
io::ReplayAction windowAction(const nlohmann::json& a, const std::string& source, std::size_t i) {
  const nlohmann::json doc = {{"version", 1}, {"actions", nlohmann::json::array({a})}};
  std::vector<io::ReplayAction> parsed;
  try {
    parsed = io::parseReplayScript(doc.dump(), source);
  } catch (const Error& e) {
    std::string why = e.what();
    const std::string prefix = source + ": ";
    if (why.rfind(prefix, 0) == 0) why = why.substr(prefix.size());
    throw Error(source, "action " + std::to_string(i) + ": " + why);
  }
  using K = io::ReplayAction::Kind;
  const K k = parsed.at(0).kind;
  if (k != K::Events && k != K::Wait && k != K::Screenshot && k != K::Quit && k != K::SaveLayout)
    throw Error(source, "action " + std::to_string(i) + ": \"" + a.begin().key() +
                            "\" is a viewer action that annotate-scene's window does not take");
  return parsed.at(0);
}

std::string fmt(const char* f, double a, double b = 0, double c = 0) {
  char buf[200];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}

}  // namespace

std::vector<nlohmann::json> readAnnotationReplay(const std::string& path) {
  const nlohmann::json j = io::readJsonFile(path);
  if (!j.is_object() || !j.contains("actions") || !j.at("actions").is_array())
    throw Error(path, "is not a replay ({\"version\": 1, \"actions\": [...]})");
  std::vector<nlohmann::json> actions(j.at("actions").begin(), j.at("actions").end());
  for (std::size_t i = 0; i < actions.size(); ++i) {
    if (isSceneAction(actions[i])) {
      checkSceneAction(actions[i], path, i);
    } else {
      (void)windowAction(actions[i], path, i);
    }
  }
  return actions;
}

SceneAnnotationController::SceneAnnotationController(SceneAnnotationWindowOptions o)
    : options_(std::move(o)),
      annotation_(std::make_unique<SceneAnnotation>(options_.request)),
      replay_(options_.replay.begin(), options_.replay.end()) {
  const RgbdFrame& f = annotation_->capture();
  PinholeIntrinsics k = f.intrinsics;
  camera_ = CameraController::sensor(k).resize(options_.width, options_.height);
  model_.poses.emplace();
  model_.title = options_.request.dataset + " scene " + std::to_string(options_.request.scene) +
                 " (" + options_.request.camera + ")";
  model_.dataset = true;
  refreshPanel();
}

SceneAnnotationController::~SceneAnnotationController() = default;

void SceneAnnotationController::changed() {
  drawingStale_ = true;
  picker_.reset();
  refreshPanel();
}

void SceneAnnotationController::attempt(const std::function<void()>& edit,
                                        const std::string& what) {
  try {
    edit();
    if (!what.empty()) model_.status = what;
  } catch (const Error& e) {
    model_.status = e.what();
    Log::warn(model_.status);
  }
  changed();
}

void SceneAnnotationController::refreshPanel() {
  PoseAnnotationModel& p = *model_.poses;
  const SceneAnnotation& a = *annotation_;
  p.models.clear();
  for (const auto& m : a.models(p.filter))
    p.models.emplace_back(m.id, m.name);
  p.objects.clear();
  p.issues.clear();
  const auto issues = a.issues();
  for (std::size_t i = 0; i < a.poses().objects().size(); ++i) {
    const int id = a.poses().objects()[i].modelId;
    std::string line = std::to_string(i) + ": " + a.modelName(id);
    char num[16];
    std::snprintf(num, sizeof num, " (%03d)", id);
    line += num;
    if (a.poses().objects()[i].refined.count(a.frame())) line += " refined here";
    p.objects.push_back(line);
  }
  for (const auto& issue : issues)
    p.issues.push_back("object " + std::to_string(issue.object) + ": " + issue.what);
  p.selected = a.selected() ? static_cast<int>(*a.selected()) : -1;
  p.refineFrame = a.refineFrame();
  p.canUndo = a.poses().canUndo();
  p.canRedo = a.poses().canRedo();
  p.document = a.documentPath();
  model_.frame = a.frame();
  model_.frameCount = a.frames();
}

void SceneAnnotationController::carryOutAsks() {
  PoseAnnotationModel& p = *model_.poses;
  if (p.filter != listedFilter_) {
    listedFilter_ = p.filter;
    refreshPanel();
  }
  if (p.choose) {
    p.chosenModel = *p.choose;
    p.choose.reset();
  }
  if (p.select) {
    const int i = *p.select;
    p.select.reset();
    attempt([&] { annotation_->select(static_cast<std::size_t>(i)); });
  }
  if (p.setRefineFrame) {
    annotation_->setRefineFrame(*p.setRefineFrame);
    p.setRefineFrame.reset();
    refreshPanel();
  }
  if (std::exchange(p.snap, false)) key(ViewerKey::Snap);
  if (std::exchange(p.remove, false)) key(ViewerKey::DeleteObject);
  if (std::exchange(p.undo, false)) key(ViewerKey::Undo);
  if (std::exchange(p.redo, false)) key(ViewerKey::Redo);
  if (std::exchange(p.writeScene, false)) key(ViewerKey::WriteScene);
  if (model_.requests.frame) {
    const int f = *model_.requests.frame;
    model_.requests.frame.reset();
    attempt([&] { annotation_->setFrame(f); }, "frame " + std::to_string(f));
  }
  if (std::exchange(model_.requests.quit, false)) quit_ = true;
}

void SceneAnnotationController::update() {
  playReplay();
  carryOutAsks();
}

void SceneAnnotationController::playReplay() {
  if (screenshot_ || !replayEvents_.empty()) return;
  if (waitFrames_ > 0) {
    --waitFrames_;
    return;
  }
  if (replay_.empty()) return;
  const nlohmann::json a = std::move(replay_.front());
  replay_.pop_front();
  if (isSceneAction(a)) {
    attempt([&] { model_.status = runSceneAction(*annotation_, a); });
    Log::info(model_.status);
    return;
  }
  const io::ReplayAction w = windowAction(a, options_.replaySource, 0);
  using K = io::ReplayAction::Kind;
  switch (w.kind) {
    case K::Events:
      replayEvents_.assign(w.events.begin(), w.events.end());
      break;
    case K::Wait:
      waitFrames_ = w.number;
      break;
    case K::Screenshot:
      screenshot_ = w.text;
      break;
    case K::SaveLayout: {  // the buttons as the panel drew them (window coordinates)
      nlohmann::json j;
      j["buttons"] = nlohmann::json::object();
      for (const auto& [name, r] : model_.buttons)
        j["buttons"][name] = {r.x, r.y, r.width, r.height};
      attempt([&] { io::writeFileAtomic(w.text, j.dump(1)); }, "wrote " + w.text);
      break;
    }
    default:  // Quit (readAnnotationReplay let nothing else through)
      quit_ = true;
      break;
  }
}

std::optional<InputEvent> SceneAnnotationController::scriptedInput() {
  if (replayEvents_.empty() || screenshot_) return std::nullopt;
  InputEvent e = replayEvents_.front();
  replayEvents_.pop_front();
  return e;
}

void SceneAnnotationController::screenshotTaken(const std::string& path, const ImageRgba8& pixels) {
  screenshot_.reset();
  try {
    io::writePng(path, pixels);
    model_.status = "wrote " + path;
  } catch (const Error& e) {
    model_.status = e.what();
  }
}

void SceneAnnotationController::resize(int width, int height) {
  if (width <= 0 || height <= 0) return;
  camera_ = camera_.resize(width, height);
  model_.viewWidth = width;
  model_.viewHeight = height;
}

std::optional<Eigen::Vector3d> SceneAnnotationController::tablePoint(
    const Eigen::Vector2d& pixel) const {
  const Eigen::Vector3d eye = camera_.eye();
  const Eigen::Vector3d dir = (camera_.pointAtDepth(pixel, 1.0) - eye).normalized();
  const Eigen::Matrix4d toTable = annotation_->cameraToTable();
  const Eigen::Vector3d o = toTable.topLeftCorner<3, 3>() * eye + toTable.topRightCorner<3, 1>();
  const Eigen::Vector3d d = toTable.topLeftCorner<3, 3>() * dir;
  if (std::abs(d.z()) < 1e-9) return std::nullopt;
  const double t = -o.z() / d.z();
  if (!(t > 0)) return std::nullopt;
  return eye + t * dir;
}

std::optional<std::size_t> SceneAnnotationController::objectAt(const Eigen::Vector2d& pixel) {
  const auto meshes = annotation_->posedMeshes();
  if (meshes.empty()) return std::nullopt;
  if (!picker_) {
    picker_ = std::make_unique<RayCaster>();
    for (const auto& m : meshes) {
      Mesh posed = *m.mesh;
      for (auto& v : posed.vertices)
        v = (m.toCamera.topLeftCorner<3, 3>() * v.cast<double>() +
             m.toCamera.topRightCorner<3, 1>())
                .cast<float>();
      picker_->addMesh(posed);
    }
    picker_->commit();
  }
  const Eigen::Vector3d eye = camera_.eye();
  const Eigen::Vector3d dir = (camera_.pointAtDepth(pixel, 1.0) - eye).normalized();
  const RayHit hit = picker_->cast(eye.cast<float>(), dir.cast<float>(), 1e-4f);
  if (!hit.hit) return std::nullopt;
  return static_cast<std::size_t>(hit.mesh);
}

void SceneAnnotationController::press(const InputEvent& e) {
  pressed_ = e.button;
  shift_ = e.shift;
  control_ = e.control;
  pressPixel_ = lastPixel_ = e.pixel;
  draggingObject_ = false;
  if (e.button != MouseButton::Left) return;
  PoseAnnotationModel& p = *model_.poses;
  if (p.chosenModel >= 0) {  // drop the chosen model where the click meets the table
    const auto point = tablePoint(e.pixel);
    const int id = p.chosenModel;
    attempt([&] {
      if (!point) throw Error("that click does not meet the table: click on the table");
      const std::size_t i = annotation_->addOnTable(id, *point);
      model_.status = "added " + annotation_->modelName(id) + " as object " + std::to_string(i) +
                      ": drag to slide it, Shift+drag to turn it, Space to snap";
    });
    p.chosenModel = -1;
    return;
  }
  const auto hit = objectAt(e.pixel);
  if (!hit) return;
  attempt([&] { annotation_->select(*hit); });
  const auto point = tablePoint(e.pixel);
  if (point) {
    draggingObject_ = true;
    dragStartPoint_ = *point;
    dragStartPose_ = annotation_->pose(*hit);
  }
}

void SceneAnnotationController::drag(const InputEvent& e) {
  const Eigen::Vector2d from = lastPixel_;
  lastPixel_ = e.pixel;
  if (!pressed_) return;
  if (*pressed_ == MouseButton::Right) {
    camera_ = camera_.rotate(NavigationStyle::Turntable, from, e.pixel);
    return;
  }
  if (*pressed_ == MouseButton::Middle) {
    camera_ = camera_.pan(e.pixel - from);
    return;
  }
  if (!draggingObject_) return;
  const Eigen::Matrix4d toTable = annotation_->cameraToTable();
  Eigen::Matrix4d pose;
  if (control_) {  // a free turn about the object's centre, as if rolling a ball under the cursor
    const double perPixel = 2 * M_PI / std::max(1, camera_.width);
    const Eigen::Vector2d d = (e.pixel - pressPixel_) * perPixel;
    const Eigen::Matrix3d r = toTable.topLeftCorner<3, 3>();
    // Dragging right turns it about the view's down axis, dragging down about its right axis.
    const Eigen::Vector3d axis = r * (camera_.down() * d.x() - camera_.right() * d.y());
    pose = moveFreely(dragStartPose_, toTable, axis, Eigen::Vector3d::Zero());
  } else if (shift_) {  // a turn about the table's normal: a picture width is a full turn
    const double angle = (e.pixel.x() - pressPixel_.x()) / std::max(1, camera_.width) * 2 * M_PI;
    pose = turnAboutTableNormal(dragStartPose_, toTable, angle);
  } else {
    const auto point = tablePoint(e.pixel);
    if (!point) return;
    const Eigen::Vector3d d = toTable.topLeftCorner<3, 3>() * (*point - dragStartPoint_);
    pose = slideOnTable(dragStartPose_, toTable, d.x(), d.y());
  }
  try {
    annotation_->dragTo(pose);
  } catch (const Error& err) {
    model_.status = err.what();
  }
  drawingStale_ = true;
  picker_.reset();
}

void SceneAnnotationController::release() {
  pressed_.reset();
  if (draggingObject_) {
    draggingObject_ = false;
    attempt([&] { annotation_->endDrag(); });
  }
}

void SceneAnnotationController::handle(const InputEvent& e) {
  using K = InputEvent::Kind;
  switch (e.kind) {
    case K::Press:
      press(e);
      break;
    case K::Move:
      drag(e);
      break;
    case K::Release:
      release();
      break;
    case K::Scroll:
      camera_ = camera_.zoomToCursor(e.scrollSteps, e.pixel);
      break;
    case K::Key:
      key(e.key);
      break;
    case K::Leave:
      break;
  }
}

void SceneAnnotationController::key(ViewerKey k) {
  switch (k) {
    case ViewerKey::Snap:
      attempt([&] {
        const auto t0 = std::chrono::steady_clock::now();
        const IcpResult r = annotation_->snap();
        const double ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count();
        model_.poses->lastSnap =
            "snapped: fitness " + fmt("%.3f, RMSE %.2f mm, %.0f ms", r.fitness, r.rmse * 1000, ms);
        model_.status = model_.poses->lastSnap;
      });
      break;
    case ViewerKey::DeleteObject:
      attempt([&] { annotation_->removeSelected(); }, "removed");
      break;
    case ViewerKey::WriteScene:
      attempt([&] {
        const io::SceneWriteSummary w = annotation_->writeScene();
        model_.status =
            "wrote the scene: " + std::to_string(w.frames) + " frame(s), " +
            std::to_string(w.objects) + " objects, " +
            fmt("%.1f s (collision labels %.1f s)", w.imageSeconds + w.collisionSeconds,
                w.collisionSeconds) +
            (w.issues.empty() ? "" : "; " + std::to_string(w.issues.size()) + " flagged");
      });
      break;
    case ViewerKey::NextObject: {
      const std::size_t n = annotation_->poses().objects().size();
      if (n)
        attempt([&] {
          annotation_->select(annotation_->selected() ? (*annotation_->selected() + 1) % n : 0);
        });
      break;
    }
    case ViewerKey::Undo:
      attempt([&] { model_.status = annotation_->undo() ? "undone" : "nothing to undo"; });
      break;
    case ViewerKey::Redo:
      attempt([&] { model_.status = annotation_->redo() ? "redone" : "nothing to redo"; });
      break;
    case ViewerKey::NextFrame:
    case ViewerKey::PreviousFrame: {
      const int f = annotation_->frame() + (k == ViewerKey::NextFrame ? 1 : -1);
      if (f >= 0 && f < annotation_->frames()) model_.requests.frame = f;
      break;
    }
    case ViewerKey::ResetCamera:
    case ViewerKey::SensorView:
      camera_ = CameraController::sensor(annotation_->capture().intrinsics)
                    .resize(camera_.width, camera_.height);
      break;
    case ViewerKey::ToggleUi:
      model_.showUi = !model_.showUi;
      break;
    case ViewerKey::ClearSelection:
      model_.poses->chosenModel = -1;
      break;
    case ViewerKey::Quit:
      quit_ = true;
      break;
    default:
      break;
  }
}

void SceneAnnotationController::draw(PictureRenderer& renderer) {
  if (drawingStale_) {
    const int highlight = annotation_->selected() ? static_cast<int>(*annotation_->selected()) : -1;
    drawing_ = annotationDrawing(*annotation_, annotation_->capture().width, true, highlight);
    drawingStale_ = false;
    uploaded_ = false;
  }
  if (!uploaded_) {
    renderer.setCloud(drawing_.cloud);
    renderer.setGrasps({}, {}, {}, nullptr);
    renderer.setOverlay(drawing_.veil, {}, {});
    uploaded_ = true;
  }
  PictureStyle style;
  style.legendPlacement = LegendPlacement::RightColumn;
  renderer.draw(&drawing_.points, style, camera_.toViewSpec(), nullptr, &drawing_.overlay);
}

}  // namespace graspscope::app
