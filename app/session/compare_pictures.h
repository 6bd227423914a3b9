// graspscope: app/session/compare_pictures.h — one frame of two runs side by side: the frame from
// its own camera, zoomed onto the objects and both runs' ranked grippers (the same view for
// both pictures), each run's grasps coloured by what happened to them (ColormapId::Transition).
#pragma once

#include <string>

#include "engine/camera/view_spec.h"
#include "engine/image/image.h"
#include "io/dataset/grasp_transitions.h"

namespace graspscope {
class PictureRenderer;
}

namespace graspscope::app {

struct ComparedFramePictures {
  ImageRgba8 a, b;
  ViewSpec view;  ///< the fitted camera both were drawn from
};

/// Draws scene `scene`, frame `frame` of `dataset` twice, with A's and with B's ranked grasps of
/// `match`, `width` pixels wide (the sensor's aspect). Throws graspscope::Error naming a file
/// that cannot be read.
ComparedFramePictures renderComparedFrame(PictureRenderer& renderer, const std::string& dataset,
                                          const std::string& camera, int scene, int frame,
                                          const io::FrameGraspMatch& match, int width);

}  // namespace graspscope::app
