// graspscope: app/session/picture_flags.cpp
#include "app/session/picture_flags.h"

#include "app/session/request_parsing.h"
#include "engine/core/error.h"

namespace graspscope::app {

PictureSettings PictureFlags::settings(const GivenFlags& flags,
                                       const std::optional<ViewState>& state) const {
  PictureSettings s;
  if (state) s.apply(state->display);
  const auto given = [&](const char* flag) { return flags.count(flag) > 0; };
  if (given("--color") || !state) s.color = color;
  if (given("--colormap"))
    s.colormap = colormap;
  else if (!state || given("--color"))
    s.colormap = defaultColormapFor(s.color);
  if (!range.empty()) s.range = parseRange(range, "--range");
  if (given("--point-size")) {
    if (!(pointSize > 0) || !(pointSize <= 256))
      throw Error("--point-size must be a diameter in pixels in (0, 256], not " +
                  std::to_string(pointSize));
    s.pointSize = pointSize;
  }
  if (given("--no-legend")) s.legend = false;
  if (given("--hide-background")) s.hideBackground = true;
  if (!background.empty()) s.background = parseColor(background, "--background");
  if (given("--nms") && given("--no-nms")) throw Error("--nms and --no-nms contradict each other");
  // The overlay the README promises is the top 50 after grasp NMS, not 50 copies of one grasp;
  // grasps with verdicts are shown as the evaluator ranked them (a filter may show NMS's losers).
  if (given("--nms"))
    s.nms = true;
  else if (given("--no-nms"))
    s.nms = false;
  else if (!state)
    s.nms = grasps.verdicts.empty();
  if (given("--collision")) s.collision = true;
  if (given("--show-collided")) s.showCollided = true;
  if (given("--top") || !state) s.top = grasps.top;
  if (given("--per-object") || !state) s.perObject = grasps.perObject;
  if (given("--min-score")) s.minScore = grasps.minScore;
  s.graspColormap = grasps.colormap;
  const GraspStyle gs = grasps.style();
  s.graspRange = gs.range;
  s.graspAutoRange = gs.autoRange;
  if (!grasps.color.empty()) {
    s.graspColor = grasps.color;
  } else if (!grasps.verdicts.empty()) {
    s.graspColor = "verdict";
  }
  if (!grasps.verdictFilter.empty()) s.verdictFilter = grasps.verdictFilter;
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
    if (!given.count("--scene")) so.input.scene = state->frame->scene;
    if (!given.count("--frame")) so.input.frame = state->frame->frame;
    if (!given.count("--camera")) so.input.camera = state->frame->camera;
  }
  so.bundle = bundle;
  so.model = model;

  so.bundleBatch = batch;
  so.annotations = annotations;
  so.grasps = grasps.path;
  so.verdicts = grasps.verdicts;
  so.allowFarGrasps = grasps.allowFar;

  so.groundTruthGraspness = s.color == "graspness" || s.color == "error";
  return so;
}

}  // namespace graspscope::app
