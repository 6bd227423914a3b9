// graspscope: app/controller/scene_annotation_controller.h — annotate-scene's window, without
// GL or ImGui: the mouse and keys become SceneAnnotation edits (drop on the table, slide, turn,
// snap, undo), the panel's asks are carried out, and a replay can drive it all.
#pragma once

#include <deque>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "app/session/annotation_picture.h"
#include "app/session/scene_annotation.h"
#include "engine/interaction/camera_controller.h"
#include "engine/scene/viewer_model.h"
#include "viewer/window/viewer_client.h"

namespace graspscope {
class RayCaster;
}

namespace graspscope::app {

struct SceneAnnotationWindowOptions {
  AnnotateSceneRequest request;
  int width = 1280, height = 720;
  /// Actions of annotate-scene's scripts (add, snap, ...) and of the viewer's replays (click,
  /// drag, key, scroll, move, wait, screenshot, quit), checked by readAnnotationReplay.
  std::vector<nlohmann::json> replay;
  std::string replaySource;
};

/// Reads and checks a replay file for the annotation window; throws graspscope::Error naming
/// the file and the action.
std::vector<nlohmann::json> readAnnotationReplay(const std::string& path);

class SceneAnnotationController final : public ViewerClient {
 public:
  explicit SceneAnnotationController(SceneAnnotationWindowOptions options);
  ~SceneAnnotationController() override;

  ViewerModel& model() override { return model_; }
  void handle(const InputEvent& event) override;
  std::optional<InputEvent> scriptedInput() override;
  void resize(int width, int height) override;
  void update() override;
  void draw(PictureRenderer& renderer) override;
  std::optional<std::string> screenshotWanted() override { return screenshot_; }
  void screenshotTaken(const std::string& path, const ImageRgba8& pixels) override;
  bool wantsQuit() const override { return quit_; }

  SceneAnnotation& annotation() { return *annotation_; }
  const CameraController& camera() const { return camera_; }

 private:
  void refreshPanel();
  void carryOutAsks();
  void playReplay();
  void key(ViewerKey key);
  void press(const InputEvent& e);
  void drag(const InputEvent& e);
  void release();
  /// Where the view's ray through `pixel` meets the table, in the current camera's frame.
  std::optional<Eigen::Vector3d> tablePoint(const Eigen::Vector2d& pixel) const;
  /// The posed object under `pixel`, if any.
  std::optional<std::size_t> objectAt(const Eigen::Vector2d& pixel);
  void attempt(const std::function<void()>& edit, const std::string& what = "");
  void changed();

  SceneAnnotationWindowOptions options_;
  std::unique_ptr<SceneAnnotation> annotation_;
  ViewerModel model_;
  CameraController camera_;
  AnnotationDrawing drawing_;
  bool drawingStale_ = true, uploaded_ = false;
  std::string listedFilter_;  ///< the search text the model list was made for
  std::unique_ptr<RayCaster> picker_;
  // Mouse.
  std::optional<MouseButton> pressed_;
  bool shift_ = false, control_ = false, draggingObject_ = false;
  Eigen::Vector2d pressPixel_ = Eigen::Vector2d::Zero(), lastPixel_ = Eigen::Vector2d::Zero();
  Eigen::Matrix4d dragStartPose_ = Eigen::Matrix4d::Identity();
  Eigen::Vector3d dragStartPoint_ = Eigen::Vector3d::Zero();
  // Replay.
  std::deque<nlohmann::json> replay_;
  std::deque<InputEvent> replayEvents_;
  int waitFrames_ = 0;
  std::optional<std::string> screenshot_;
  bool quit_ = false;
};

}  // namespace graspscope::app
