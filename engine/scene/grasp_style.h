// graspscope: engine/scene/grasp_style.h
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "engine/camera/view_spec.h"
#include "engine/grasp/grasp.h"
#include "engine/grasp/gripper.h"
#include "engine/scene/point_style.h"

namespace graspscope {

/// How grasps are drawn: grippers coloured by score through a colormap (graspnetAPI's
/// red = good, blue = bad by default, over the fixed range 0–1 like its figures, or with
/// autoRange over the scores shown, which the legend's title then states), flagged grasps
/// (collided) in one distinct colour.
struct GraspStyle {
  ColormapId colormap = ColormapId::GraspNet;
  std::optional<ValueRange> range;  ///< fixed range; else 0–1, or the scores' with autoRange
  bool autoRange = false;
  Eigen::Vector3f flaggedColor{1.0f, 0.84f, 0.0f};
  std::string flaggedLabel = "collides";
  bool legend = true;
  /// Categorical colouring (a categorical colormap such as "verdict"): the name of each id,
  /// and the legend's title; the ids come with the values passed to resolveGraspStyle.
  std::vector<std::string> categoryNames;
  std::string title = "grasp score";
};

/// A grasp style checked against the grasps it will draw.
struct ResolvedGraspStyle {
  GraspStyle style;
  ValueRange range;
  std::optional<LegendSpec> legend;
};

/// `values` (one per shown grasp) are the colour values when they are not the scores: palette
/// ids for a categorical style, whose legend then lists the ids present by name.
ResolvedGraspStyle resolveGraspStyle(const GraspGroup& shown, const std::vector<bool>& flagged,
                                     const GraspStyle& style,
                                     const std::vector<float>* values = nullptr);

/// How thick a gripper's fingers should look in a width×height picture: graspnetAPI's 4 mm
/// fingers are 1–2 px sticks at 640×360, so the thickness follows the picture size instead.
double gripperPixelsFor(int width, int height);

/// The drawing gripper thickened for `view`: fingers, palm and tail grow (outwards, never into
/// the grasp) until the median shown grasp's fingers are `minPixels` thick on screen; never
/// thinner than `gripper`. Lengths, width and depth stay the grasp's own.
DrawingGripper pictureGripper(const DrawingGripper& gripper, const GraspGroup& shown,
                              const ViewSpec& view, double minPixels);

}  // namespace graspscope
