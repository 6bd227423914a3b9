// graspscope: app/session/explain_picture.h — one explained grasp drawn in 3D: the evaluator's
// scene points around its object, the object's mesh, the gripper with the evaluator's collision
// boxes, the points that hit each part, the contacts with their normals and friction cones, and
// the line along which the jaws close.
#pragma once

#include <string>
#include "app/session/explain_request.h"

#include "engine/image/image.h"

namespace graspscope {
class PictureRenderer;
}

namespace graspscope::app {

/// Draws `explained` from the side of the gripper (looking along its height axis, tilted
/// towards the camera that saw the frame), framed so that the gripper, its object's
/// surroundings and the cones fill the picture beside the legends. Throws graspscope::Error for
/// a size outside 64–4096. Without `legends` (a report's close-ups) the grasp fills the picture.
ImageRgba8 renderExplanation(PictureRenderer& renderer, const ExplainedGrasp& explained,
                             int width = 960, int height = 720, bool legends = true);

/// renderExplanation with a renderer of its own (EGL, headless), written to `png`: for callers
/// that hold no PictureRenderer (Python).
void writeExplanationPicture(const ExplainedGrasp& explained, const std::string& png,
                             int width = 960, int height = 720);

}  // namespace graspscope::app
