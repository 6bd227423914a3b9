// graspscope: engine/scene/viewer_model.h — everything the window's panels show and edit, as
// plain data. The panels (viewer/ui) read it and write requests into it; the controller (app)
// fills it and carries the requests out. Neither side knows the other, and the controller is
// testable without ImGui or GL.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "engine/annotation/annotations.h"
#include "engine/grasp/grasp.h"
#include "engine/grasp/grasp_inspection.h"
#include "engine/interaction/camera_controller.h"
#include "engine/interaction/saved_views.h"
#include "engine/scene/histogram.h"
#include "engine/scene/picture_settings.h"

namespace graspscope {

/// A colouring the field panel offers.
struct FieldChoice {
  std::string name;   ///< what PictureSettings::color takes ("rgb", "graspness", ...)
  std::string label;  ///< what the panel shows
  bool available = true;
  std::string why;  ///< when not available: what it needs
};

/// What lies under the cursor.
struct HoverInfo {
  std::optional<std::size_t> point;  ///< index into the shown cloud
  Eigen::Vector3f position = Eigen::Vector3f::Zero();
  std::vector<std::pair<std::string, float>> values;  ///< every field at that point
  std::optional<std::size_t> grasp;                   ///< index into the input grasps
};

/// A row of the grasp list.
struct GraspListEntry {
  std::size_t index = 0;  ///< into the input grasps
  float score = 0, width = 0, depth = 0;
  int objectId = -1;
  bool flagged = false;  ///< drawn in the collided colour
  GraspVerdict verdict = GraspVerdict::Unset;
  int evalCategory = -1;  ///< VerdictCategory of the evaluation, −1 without verdicts
  std::string evalName;   ///< its name
  // With --compare: the run it belongs to, its row there, what happened, its partner's verdict.
  char run = 0;  ///< 'A', 'B', or 0 without --compare
  std::size_t runRow = 0;
  int change = 0;  ///< GraspChange id, 0 for no ranked position
  int partnerCategory = -1;
  std::string partnerName;  ///< the matched grasp's verdict in the other run, empty for none
};

/// A 300-view graspness landscape as a sphere of view directions.
struct LandscapeSphere {
  std::string title;                   ///< "ground truth" or "predicted"
  std::vector<Eigen::Vector3f> views;  ///< unit approach directions (camera frame)
  std::vector<float> values;           ///< per view, [0, 1]
  int best = -1;
};

/// The 12 in-plane angles × 4 depths of one view (GraspNet's label grid), row = angle.
struct AngleDepthTable {
  std::string title;
  int view = -1;  ///< template view
  std::array<float, 48> score{}, width{};
  std::array<std::uint8_t, 48> collision{};
  bool hasCollision = false;
  bool scoreIsFriction = false;  ///< GT: μ (lower is better, 0 = no grasp); predicted: a score
};

/// The seed inspector: a picked point's landscapes and the chosen view's grasp table.
struct SeedInspection {
  std::size_t point = 0;
  Eigen::Vector3f position = Eigen::Vector3f::Zero();
  std::optional<LandscapeSphere> groundTruth, predicted;
  std::string groundTruthNote, predictedNote;  ///< where the values came from, or why none
  int chosenView = -1;
  std::optional<AngleDepthTable> groundTruthTable, predictedTable;
};

/// What the annotation panel needs to know.
struct AnnotationStatus {
  std::string sidecar;  ///< where it autosaves
  bool saved = true;
  std::string lastError;
  bool canUndo = false, canRedo = false;
  std::size_t good = 0, bad = 0, paintedPoints = 0;
  std::optional<GraspAnnotation> current;  ///< of the inspected grasp
};

/// What the mouse does on a left click.
enum class ClickTool { Inspect, Paint };

/// annotate-scene's panel: the model list, the posed objects and what to do with them.
struct PoseAnnotationModel {
  std::string filter;                               ///< the list's search text (the panel edits it)
  std::vector<std::pair<int, std::string>> models;  ///< id and name, filtered
  int chosenModel = -1;              ///< what a click on the table drops (-1: a click selects)
  std::vector<std::string> objects;  ///< "0: box_003", with its flags
  int selected = -1;
  std::string lastSnap;  ///< "fitness 0.93, RMSE 1.4 mm, 18 ms"
  std::vector<std::string> issues;
  bool refineFrame = false, canUndo = false, canRedo = false;
  std::string document;  ///< where it autosaves
  // Asks.
  std::optional<int> choose, select;
  bool snap = false, remove = false, writeScene = false, undo = false, redo = false;
  std::optional<bool> setRefineFrame;
};

/// One brush stroke as a remote page paints it: the brush centres along the drag, in the
/// picture's pixels, painted as the window paints a drag (one undo step).
struct BrushStroke {
  PointLabel label = PointLabel::Graspable;
  float radius = 12.f;
  std::vector<Eigen::Vector2d> pixels;
};

/// Asks from the panels, carried out by the controller after the frame.
struct ViewerRequests {
  /// resetCamera: back to the opening view (R); orbitView: the framed orbit of the scene.
  bool resetCamera = false, sensorView = false, orbitView = false;
  bool saveView = false;                    ///< bookmark the camera (a saved view)
  std::optional<std::string> saveViewFile;  ///< write the view state JSON for `render --view`
  bool screenshot = false;
  std::optional<std::string> screenshotFile;
  std::optional<std::string> restoreView;  ///< a saved view's name
  std::optional<int> frame;
  std::optional<std::string> camera;
  std::optional<std::size_t> inspectGrasp;
  /// Inspect a point of the shown cloud (its seed landscapes), as a click on it would.
  std::optional<std::size_t> inspectPoint;
  std::optional<int> chooseView;
  bool clearSelection = false;
  std::optional<GraspAnnotation>
      annotateGrasp;  ///< verdict, reason and note of the inspected grasp
  bool clearGraspAnnotation = false;
  std::optional<BrushStroke> paintStroke;
  bool undo = false, redo = false;
  bool exportGrasps = false, exportPointLabels = false;
  bool quit = false;
};

/// Where a window panel or button was drawn: pixels, origin top-left (point_style.h's
/// PixelRect is the corner form that picture legends use).
struct PanelRect {
  float x = 0, y = 0, width = 0, height = 0;
  std::string name;      ///< The ImGui window's name ("graspscope", "inspector", ...).
  bool scrolls = false;  ///< Its content is taller than it: part of it needs scrolling.
  bool contains(float px, float py) const {
    return px >= x && py >= y && px < x + width && py < y + height;
  }
  friend bool operator==(const PanelRect&, const PanelRect&) = default;
};

/// The window's whole state besides the picture itself.
struct ViewerModel {
  PictureSettings settings;
  NavigationStyle navigation = NavigationStyle::Turntable;
  /// Camera-to-world rotation of the current view (OpenCV axes), so inspector widgets show
  /// view spheres turned the way the scene is.
  Eigen::Matrix3d cameraRotation = Eigen::Matrix3d::Identity();
  int viewWidth = 0, viewHeight = 0;
  bool zUp = false;  ///< turntable about +z instead of the frame's up
  std::vector<FieldChoice> fields;
  std::string resolvedColor;  ///< what "auto" became
  ValueRange resolvedRange;
  float resolvedPointSize = 0;
  std::optional<Histogram> histogram;
  std::optional<ValueRange> dataRange;
  std::size_t grasps = 0;  ///< all grasps of the input
  /// Why --grasps shows nothing on this frame (another frame's file, a frame the dump lacks).
  std::string graspsNotice;
  std::vector<GraspListEntry> graspList;
  std::size_t graspsInput = 0, graspsAfterNms = 0, graspsAfterCollision = 0;
  std::optional<HoverInfo> hover;
  std::optional<Eigen::Vector2d> cursor;  ///< last mouse position over the picture
  std::optional<SeedInspection> seed;
  std::optional<GraspInspection> grasp;
  ClickTool tool = ClickTool::Inspect;
  PointLabel brushLabel = PointLabel::Graspable;
  float brushRadius = 12.f;  ///< pixels
  AnnotationStatus annotation;
  bool dataset = false;
  int frame = 0, frameCount = 1;
  std::string camera;
  std::vector<std::string> cameras;
  SavedViews savedViews;
  std::string title;  ///< the input
  std::size_t points = 0;
  bool hasBundle = false;
  bool hasVerdicts = false;  ///< evaluation verdicts loaded (--verdicts)
  bool comparing = false;    ///< a second run loaded (--compare)

  std::string status;  ///< last message (error or what was written)
  float frameMs = 0;
  std::size_t pointStride = 1;  ///< > 1: this moving frame draws every k-th point
  bool showUi = true;
  /// The panels drawn last frame, in framebuffer pixels (empty with the panels hidden): the
  /// picture keeps its legends out from under them.
  std::vector<PanelRect> panels;
  /// Where the picture may draw its legends (framebuffer pixels), chosen by the panels so no
  /// legend hides under one; unset with the panels hidden.
  std::optional<PanelRect> legendArea;
  int legendTextScale = 0;  ///< The panels' text scale, for legends that match it.
  /// The legends of the last drawn picture (framebuffer pixels), for layout checks.
  std::vector<PanelRect> legends;
  /// Named buttons as drawn last frame, in window coordinates (what X events use), so a test
  /// can press one with real input; written by the panels.
  std::map<std::string, PanelRect> buttons;
  ViewerRequests requests;
  /// Set in annotate-scene's window, which shows this panel instead of the viewer's.
  std::optional<PoseAnnotationModel> poses;
};

}  // namespace graspscope
