// graspscope: app/session/picture_flags.cpp
#include "app/session/picture_flags.h"

#include "app/session/request_parsing.h"
#include "engine/core/error.h"

namespace graspscope::app {

PictureSettings PictureFlags::settings(const std::optional<ViewState>& state) const {
  PictureSettings s;
  if (state) state->display.applyTo(s);
  display.applyTo(s);
  // A colouring chosen without a colormap opens with its own (coolwarm for signed differences).
  if (!display.has("colormap") && (!state || display.has("color")))
    s.colormap = defaultColormapFor(s.color);
  // The overlay the README promises is the top 50 after grasp NMS, not 50 copies of one grasp;
  // grasps with verdicts are shown as the evaluator ranked them (a filter may show NMS's losers).
  const bool judged = !grasps.verdicts.empty() || !grasps.compare.empty();
  if (!display.has("nms") && !state) s.nms = !judged;
  if (!display.has("grasp_color") && judged)
    s.graspColor = grasps.compare.empty() ? "verdict" : "transition";
  s.collisionVoxel = grasps.collide.voxel;
  s.collisionOptions = grasps.collide.options();
  return s;
}

SessionOptions PictureFlags::session(const InputFlags& input, const GivenFlags& given,
                                     const std::optional<ViewState>& state,
                                     const PictureSettings& s) const {
  SessionOptions so;
  so.input = input;
  if (state && state->frame) {  // the frame the window showed, unless flags say otherwise
    if (!given.count("scene")) so.input.scene = state->frame->scene;
    if (!given.count("frame")) so.input.frame = state->frame->frame;
    if (!given.count("camera")) so.input.camera = state->frame->camera;
  }
  so.bundle = bundle;
  so.model = model;

  so.bundleBatch = batch;
  so.annotations = annotations;
  so.grasps = grasps.path;
  so.verdicts = grasps.verdicts;
  so.compareGrasps = grasps.compare;
  so.compareVerdicts = grasps.compareVerdicts;
  so.allowFarGrasps = grasps.allowFar;

  so.groundTruthGraspness = s.color == "graspness" || s.color == "error";
  return so;
}

}  // namespace graspscope::app
