// graspscope: app/controller/viewer_controller.h — the window's brain, without GL or ImGui: the
// session, the camera, picking, inspectors, annotations with autosave, frame navigation and replay.
// The window (viewer/window) feeds it events and draws what it composes; tests drive it
// directly.
#pragma once

#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "app/session/picture_composer.h"
#include "app/session/picture_flags.h"
#include "app/session/scene_session.h"
#include "engine/interaction/camera_controller.h"
#include "engine/scene/view_state.h"
#include "engine/scene/viewer_model.h"
#include "io/annotation/annotation_sidecar.h"
#include "io/formats/replay_script.h"
#include "viewer/window/viewer_client.h"

namespace graspscope::app {

struct ViewerOptions {
  SessionOptions session;
  PictureSettings settings;
  std::optional<ViewState> view;  ///< --view FILE.json: camera, display and frame
  int width = 1280, height = 720;
  /// While the camera moves the window draws at most about this many points (every k-th
  /// point, a deterministic subset); the frame after it stops is exact again. 0: always exact.
  std::size_t interactivePointBudget = 60000;
  /// While the camera moves, the budget follows the measured frame time towards this many
  /// milliseconds (between 4,000 points and interactivePointBudget); 0: a fixed budget.
  double interactiveFrameMs = 1000.0 / 60.0;
  GripperSpec gripper;
  /// Show the cached scene image in frames that change nothing of it (false: draw every frame,
  /// as before the cache; for benchmarks).
  bool cacheSceneAtRest = true;
  std::string annotations;  ///< sidecar path (default: beside the input)
  /// Where unsaveable annotations go on quit or frame change (empty: see
  /// ViewerController::flushAnnotationsOrRescue).
  std::string rescueAnnotationsTo;
  bool zUp = false;
  std::vector<io::ReplayAction> replay;
};

/// What a window-like caller (view, serve) starts from: the --view file's camera and display
/// (under the caller's flags, which win), the session with the view file among its inputs, the
/// gripper and the turntable axis. Throws graspscope::Error for a bad view file.
ViewerOptions viewerOptionsFor(const InputFlags& input, const PictureFlags& picture,
                               const std::string& viewFile, const GivenFlags& given, bool zUp);

class ViewerController final : public ViewerClient {
 public:
  /// Loads the input; throws graspscope::Error for bad input (nothing is written then).
  explicit ViewerController(ViewerOptions options);
  ~ViewerController() override;

  // ViewerClient.
  ViewerModel& model() override { return model_; }
  const ViewerOptions& options() const { return options_; }
  void handle(const InputEvent& event) override;
  std::optional<InputEvent> scriptedInput() override;
  void resize(int width, int height) override;
  void update() override;
  void draw(PictureRenderer& renderer) override;
  std::optional<std::string> screenshotWanted() override;
  void screenshotTaken(const std::string& path, const ImageRgba8& pixels) override;
  bool wantsQuit() const override { return quit_; }

  /// The camera as drawn now.
  ViewSpec view() const { return camera_.toViewSpec(); }
  const CameraController& camera() const { return camera_; }
  /// Puts the camera exactly at `view` (its size, intrinsics and depth range as given): a
  /// remote client that navigates on its own side (graspscope serve) says where it looks.
  void setView(const ViewSpec& view);
  /// Everything needed to render this picture headless (`render --view`).
  ViewState viewState() const;
  void saveView(const std::string& path);
  SceneSession& session() { return *session_; }
  const Picture& picture() const { return composer_->picture(); }
  const AnnotationSession* annotations() const { return annotations_.get(); }
  /// The point stride of the next draw: > 1 (level of detail) only while the camera moves.
  std::size_t pointStride() const { return pointStride_; }
  /// Saves the annotations now if they changed (also done after every edit).
  void flushAnnotations();
  /// flushAnnotations(), and when the sidecar cannot be written, saves the document to
  /// `ViewerOptions::rescueAnnotationsTo` (default: $XDG_STATE_HOME or ~/.local/state,
  /// graspscope/unsaved/NAME-<UTC time>.json) and says where. Called before the document is
  /// dropped (another frame, quit). False only when both saves failed.
  bool flushAnnotationsOrRescue();
  /// Where the last rescue save went (empty: none).
  const std::string& rescuedTo() const { return rescuedTo_; }

 private:
  void loadAnnotations();
  void refreshModel();
  void recompose();
  /// Moves an unchosen colormap along with a change of colouring (see defaultColormapFor).
  void followDefaultColormap();
  void carryOutRequests();
  void playReplay();
  /// Writes the panels' and named buttons' rectangles as JSON (replay "save_layout").
  void saveLayout(const std::string& path);
  void inspectPoint(std::size_t index);
  /// The inspector's "explain" lines for `row` (session's explainGrasp).
  void addExplanation(std::size_t row);
  void inspectGraspRow(std::size_t row);
  void chooseView(int view);
  void paintAt(const Eigen::Vector2d& pixel);
  /// Paints every brush position from `from` to `to` (a fast drag moves many pixels between
  /// two events: without the steps between them the stroke would be dotted).
  void paintAlong(const Eigen::Vector2d& from, const Eigen::Vector2d& to);
  void endStroke();
  void syncAnnotationField();
  void exportAnnotations(bool grasps);
  void click(const Eigen::Vector2d& pixel, double time);
  void hover(const Eigen::Vector2d& pixel);
  void key(ViewerKey key);
  void switchFrame(int frame, const std::string& camera);
  void orbitCamera();
  void restoreOpeningView();
  /// Wheel zoom that keeps the scene between filling the view many times over and a third of
  /// its height, so no number of wheel steps makes it a thumbnail or flies through it.
  void zoom(double steps, const Eigen::Vector2d& pixel);
  void sensorCamera();
  bool sensorView() const;
  Eigen::Vector3d worldUp() const;
  void fail(const std::string& message);
  void editAnnotations(const std::function<bool(AnnotationSession&)>& edit);

  ViewerOptions options_;
  ViewerModel model_;
  std::unique_ptr<SceneSession> session_;
  std::unique_ptr<PictureComposer> composer_;
  CameraController camera_;
  CameraController openingCamera_;   ///< what R restores
  bool openedInSensorView_ = false;  ///< then R gives the frame's own sensor view
  /// The opening sensor view was refitted to the room between the panels (once, as soon as the
  /// window reported where they are, if nobody had moved the camera yet).
  bool openingFitted_ = false;
  std::string openingCameraName_;  ///< kinect or realsense at opening
  /// Refits the untouched opening sensor view so the scene lies between the panels.
  void fitOpeningViewBetweenPanels();
  /// The camera is still the (refitted) opening view: nobody moved it.
  bool isAtOpeningView() const;
  PictureSettings composed_;  ///< the settings the current picture shows
  bool composedOnce_ = false;
  PictureChanges pending_{true, true, true};
  std::uint64_t uploadedGeneration_ = ~0ull;
  std::optional<ViewSpec> previousView_;  ///< the camera of the previous frame
  /// Everything the scene image depends on besides uploads: a frame with the same key shows
  /// the cached image (hovering, panel clicks and inspector updates redraw only the panels).
  struct SceneKey {
    ViewSpec view;
    std::size_t stride = 1;
    std::uint64_t revision = 0;
    std::optional<PanelRect> legendArea;
    int legendTextScale = 0;
    bool showUi = true;
    friend bool operator==(const SceneKey&, const SceneKey&) = default;
  };
  std::optional<SceneKey> drawnScene_;
  std::uint64_t sceneRevision_ = 0;  ///< grows with every recomposition
  std::size_t pointStride_ = 1;
  std::size_t movingBudget_ = 0;  ///< points drawn while moving (adapts to the frame time)
  bool wasMoving_ = false;
  // Annotations.
  std::unique_ptr<AnnotationSession> annotations_;
  std::unique_ptr<io::Autosaver> autosaver_;
  std::string rescuedTo_;
  std::vector<std::size_t> stroke_;  ///< points the brush touched since the press
  /// The stroke so far as overlay discs in the label's colour, drawn over every colouring.
  OverlayPoints strokeOverlay_;
  std::vector<std::uint8_t> strokeMask_;  ///< points already in strokeOverlay_
  ResolvedOverlayStyle strokeStyle_;
  bool strokeOverlayStale_ = false;
  bool annotationFieldStale_ = false;
  int predictedSeed_ = -1;  ///< bundle seed of the inspected point
  // Mouse state.
  std::optional<MouseButton> pressed_;
  Eigen::Vector2d pressPixel_ = Eigen::Vector2d::Zero(), lastPixel_ = Eigen::Vector2d::Zero();
  bool dragged_ = false, pressShift_ = false;
  double lastClickTime_ = -10;
  Eigen::Vector2d lastClickPixel_ = Eigen::Vector2d::Zero();
  // Replay.
  std::deque<io::ReplayAction> replay_;
  std::deque<InputEvent> replayEvents_;
  int waitFrames_ = 0;
  std::optional<std::string> screenshot_;
  bool quit_ = false;
};

}  // namespace graspscope::app
