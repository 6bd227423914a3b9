// graspscope: engine/scene/view_state.h — a whole picture as data: the camera plus what is
// shown and how. The window saves it; `graspscope render --view FILE.json` replays it, so the
// headless PNG is the picture the person saw.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

#include "engine/camera/view_spec.h"
#include "engine/scene/picture_settings.h"

namespace graspscope {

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
