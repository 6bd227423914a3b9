// graspscope: engine/scene/view_state.h — a whole picture as data: the camera plus what is
// shown and how. The window saves it; `graspscope render --view FILE.json` replays it, so the
// headless PNG is the picture the person saw.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

#include "engine/camera/view_spec.h"
#include "engine/color/colormap.h"

namespace graspscope {

/// Display settings of a picture; unset fields keep the renderer's defaults (or CLI flags).
struct DisplayState {
  std::optional<std::string> color;     ///< "rgb" or a field name
  std::optional<std::string> colormap;  ///< colormap name
  std::optional<ValueRange> range;
  std::optional<float> pointSize;
  std::optional<bool> legend;
  std::optional<bool> hideBackground;
  std::optional<Eigen::Vector3f> background;
  // Grasp filters.
  std::optional<bool> nms, collision, showCollided;
  std::optional<std::size_t> top;
  std::optional<std::size_t> perObject;
  std::optional<double> minScore;
  std::optional<std::string> graspColor;  ///< "score" or "friction" (verdicts need their file)
  // Selection: the point whose view landscape is drawn (camera frame).
  std::optional<Eigen::Vector3f> landscapeAt;
  /// Selection: the grasp (row of the input grasps) whose gripper contents are drawn.
  std::optional<std::size_t> inspectGrasp;
  friend bool operator==(const DisplayState&, const DisplayState&) = default;
};

/// Which frame of a dataset scene the picture shows (the window can step through frames).
struct FrameRef {
  int scene = 0, frame = 0;
  std::string camera = "kinect";
  friend bool operator==(const FrameRef&, const FrameRef&) = default;
};

struct ViewState {
  ViewSpec camera;
  DisplayState display;
  std::optional<FrameRef> frame;

  friend bool operator==(const ViewState&, const ViewState&) = default;
};

}  // namespace graspscope
