// graspscope: engine/scene/picture_settings.h — every choice behind a picture as plain values:
// the window's panels edit them, the CLI fills them from flags, a view state JSON carries them.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

#include "engine/color/colormap.h"
#include "engine/grasp/model_free_collision.h"
#include "engine/scene/view_state.h"

namespace graspscope {

/// What a picture shows and how.
struct PictureSettings {
  std::string color = "auto";  ///< "auto", "rgb" or a field
  std::string colormap = "viridis";
  std::optional<ValueRange> range;
  float pointSize = 0.f;  ///< 0 = automatic
  bool legend = true;
  bool hideBackground = false;
  std::optional<Eigen::Vector3f> background;
  // Grasps.
  bool nms = false, collision = false, showCollided = false;
  std::size_t top = 50;
  std::size_t perObject = 0;  ///< at most this many grasps per object (0: no cap)
  std::optional<double> minScore;
  std::string graspColormap = "graspnet";
  std::optional<ValueRange> graspRange;
  bool graspAutoRange = true;  ///< colour over the shown scores' range unless graspRange
  /// "score", "friction" (ground truth's mu = 1.1 - score, lower is better) or "verdict"
  /// (needs evaluation verdicts).
  std::string graspColor = "score";
  std::string verdictFilter;  ///< VerdictFilter name; empty: "evaluated" with verdicts

  double collisionVoxel = 0.01;
  CollisionOptions collisionOptions;
  // Selection.
  std::optional<Eigen::Vector3f> landscapeAt;
  float landscapeRadius = 0.03f;
  std::optional<std::size_t> inspectGrasp;

  friend bool operator==(const PictureSettings&, const PictureSettings&) = default;

  /// The parts a view state JSON keeps.

  DisplayState toDisplayState() const;
  /// Takes every field the state sets.
  void apply(const DisplayState& state);
};

/// True for colourings that are signed differences ("error" = predicted − ground-truth
/// graspness): they are drawn with a diverging map centred at 0 over a symmetric range.
bool isSignedDifference(const std::string& color);

/// The colormap a colouring opens with when none was chosen: "coolwarm" (diverging, blue below
/// 0, grey at 0, red above) for signed differences, "viridis" otherwise.
std::string defaultColormapFor(const std::string& color);

}  // namespace graspscope
