// graspscope: app/session/framed_picture.h — a picture framed automatically: the objects and the
// drawn grippers whole (nothing cut), the legends in a column beside them (report, render --view
// fit).
#pragma once

#include <string>
#include <vector>

#include "app/session/picture_composer.h"
#include "engine/camera/view_spec.h"
#include "engine/image/image.h"

namespace graspscope::app {

/// A rendered report picture and how it was laid out.
struct FramedPicture {
  ImageRgba8 image;
  ViewSpec view;                   ///< the fitted camera (render --view reproduces it)
  std::vector<PixelRect> legends;  ///< legend panels, pixels, y down
  PixelRect sceneArea;             ///< where the objects and grippers were framed
};

/// The points the picture must show whole: the frame's objects (label > 0, or every point
/// when it has no labels) and every vertex of the shown grippers as drawn.
std::vector<Eigen::Vector3d> framedContent(const SceneSession& session, const Picture& picture,
                                           const DrawingGripper& gripper);

/// Renders `settings` from `camera`'s eye and direction, zoomed and shifted so that
/// framedContent fills the picture left of the legend column (legends stacked down the right
/// edge). Point sprites grow with the zoom so the frame's pixels stay closed, unless
/// settings.pointSize is set (--point-size).
FramedPicture renderFramedPicture(PictureRenderer& renderer, SceneSession& session,
                                  PictureComposer& composer, PictureSettings settings,
                                  const ViewSpec& camera);

}  // namespace graspscope::app
