// graspscope: app/session/picture_composer.h — from a session and picture settings to what the
// renderer draws. `render` and the window both go through here, so they show the same picture.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/session/landscape_picture.h"
#include "app/session/scene_session.h"
#include "engine/eval/verdict_category.h"
#include "engine/grasp/grasp_inspection.h"

#include "engine/grasp/grasp_selection.h"
#include "engine/grasp/gripper.h"
#include "engine/image/image.h"
#include "engine/scene/grasp_style.h"
#include "engine/scene/picture_settings.h"
#include "engine/scene/point_style.h"

namespace graspscope {
class PictureRenderer;
}

namespace graspscope::app {

/// The selected grasp's gripper contents as overlay sprites (one palette colour per part).
struct GraspContentsOverlay {
  GraspInspection inspection;
  OverlayPoints points;
  ResolvedOverlayStyle style;
};

/// A picture ready to draw.
struct Picture {
  PictureStyle style;
  ResolvedPointStyle points;
  std::vector<std::uint8_t> visibility;  ///< empty = all points shown
  GraspGroup shownGrasps;
  std::vector<bool> flagged;
  std::vector<float> graspValues;  ///< colour values replacing the scores (verdict ids), or empty
  GraspSelection selection;  ///< selection.indices: rows of the session's grasps, drawing order
  std::optional<ResolvedGraspStyle> grasps;
  /// The gripper as drawn: the spec's, thickened for the picture size (pictureGripper).
  std::optional<DrawingGripper> drawnGripper;
  std::optional<LandscapeOverlay> landscape;  ///< a selected seed
  /// Why the selected point of a dataset frame has no ground-truth landscape (no label point
  /// within reach); empty when it has one. `landscape` then holds the prediction, if any.
  std::string noGroundTruth;
  std::optional<GraspContentsOverlay> graspContents;  ///< a selected grasp
  /// The inspected grasp's place in shownGrasps (drawn in its colour, the others faded).
  std::optional<std::size_t> inspectedShown;
  const ResolvedOverlayStyle* overlayStyle() const;
};

/// Which GPU uploads a PictureComposer::update() made necessary.
struct PictureChanges {
  bool grasps = false, visibility = false, overlay = false;
};

/// Keeps a picture up to date with changing settings and recomputes only what a change
/// touches: colours and ranges are cheap, the grasp pipeline (NMS, collision) and the
/// selection overlays are redone only when their own settings change.
class PictureComposer {
 public:
  PictureComposer(SceneSession& session, GripperSpec gripper);
  ~PictureComposer();

  /// Resolves settings against the session (fields computed on demand). `sensor` tells whether
  /// the view is the frame's own, for the automatic point size. Throws graspscope::Error for an
  /// unknown field or colormap, or a selection the input cannot give.
  PictureChanges update(const PictureSettings& settings, const ViewSpec& view, bool sensor);
  /// Per camera move: keeps the landscape's discs touching at the new distance.
  void followView(const ViewSpec& view);
  /// Thickens the drawn gripper for `view` now (update() does it only when the picture size
  /// changes, so a moving window camera re-uploads nothing); for views fitted after update.
  void refitGripper(const ViewSpec& view);
  /// Forgets cached parts (after the session loaded another frame).
  void invalidate();

  Picture& picture() { return picture_; }
  const Picture& picture() const { return picture_; }
  const GripperSpec& gripper() const { return gripper_; }
  /// The collision detector on the current cloud (built on first use).
  const ModelFreeCollisionDetector& detector(double voxel);

 private:
  struct Keys;
  void composePoints(const PictureSettings& s, const ViewSpec& view, bool sensor);
  void composeGrasps(const PictureSettings& s);
  void composeSelection(const PictureSettings& s, const ViewSpec& view);
  bool composeGripperThickness(const ViewSpec& view);
  void nameLabels(ResolvedPointStyle& points);

  SceneSession& session_;
  GripperSpec gripper_;
  Picture picture_;
  std::unique_ptr<Keys> keys_;
  std::unique_ptr<ModelFreeCollisionDetector> detector_;
  std::map<int, std::string> labelNames_;  ///< label value → legend name, read once
  double detectorVoxel_ = 0;
  std::uint64_t detectorGeneration_ = 0;
};

/// Uploads a picture's grasps, overlay and visibility (all of them, or only `changes`), then
/// draws it into the renderer's target. The cloud must have been set with setCloud.
void uploadPicture(PictureRenderer& renderer, const Picture& picture, const GripperSpec& gripper,
                   const PictureChanges* changes = nullptr);
void drawPicture(PictureRenderer& renderer, const Picture& picture, const ViewSpec& view);
/// uploadPicture + drawPicture + read-back, for headless pictures.
ImageRgba8 renderPicture(PictureRenderer& renderer, const Picture& picture, const ViewSpec& view,
                         const GripperSpec& gripper);

}  // namespace graspscope::app
