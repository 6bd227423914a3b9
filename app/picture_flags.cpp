// graspscope: app/picture_flags.cpp
#include "app/picture_flags.h"

#include "app/cli_support.h"
#include "engine/core/error.h"

namespace graspscope::app {

void PictureFlags::add(CLI::App& verb) {
  verb.add_option(
      "--color", color,
      "rgb, depth, height, label, graspness (ground truth), graspness_pred, objectness, error "
      "(pred - GT), annotation (painted labels) or any field of the input (auto: rgb when the "
      "input "
      "has colours, else height)");
  verb.add_option(
      "--colormap", colormap,
      "viridis, turbo, graspnet (s,0,1-s), coolwarm, gray, categorical (default: viridis; "
      "coolwarm, centred at 0, for --color error)");
  verb.add_option("--range", range, "Fixed colormap range MIN:MAX (default: the field's min:max)");
  verb.add_option(
      "--point-size", pointSize,
      "Point sprite diameter in pixels (default: 1 per depth pixel in sensor view, else from the "
      "point density)");
  verb.add_option("--background", background, "Background colour R,G,B, white, black or #rrggbb");
  verb.add_flag("--no-legend", noLegend, "Do not draw the colour legend");
  verb.add_flag("--hide-background", hideBackground,
                "Hide background points (label 0, or objectness < 0.5)");
  verb.add_option("--bundle", bundle,
                  "GSNet prediction bundle (.npz of end_points) shown with the input");
  verb.add_option("--batch", batch, "Sample of a bundle with a batch dimension")
      ->capture_default_str()
      ->check(nonNegativeInteger());
  verb.add_option("--model", model,
                  "Predict with GSNet (weights from graspscope train or a graspness_implementation "
                  "checkpoint .tar; 'default' = the shipped assets/models/gsnet_small.pt) and "
                  "show the prediction like a --bundle");
  verb.add_option(
      "--annotations", annotations,
      "Annotation sidecar JSON (default: beside the input; a dataset frame's in its scene folder)");
  grasps.add(verb);
}

PictureSettings PictureFlags::settings(const CLI::App& verb,
                                       const std::optional<ViewState>& state) const {
  PictureSettings s;
  if (state) s.apply(state->display);
  const auto given = [&](const char* flag) { return verb.count(flag) > 0; };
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

SessionOptions PictureFlags::session(const InputFlags& input, const CLI::App& verb,
                                     const std::optional<ViewState>& state,
                                     const PictureSettings& s) const {
  SessionOptions so;
  so.input = input;
  if (state && state->frame) {  // the frame the window showed, unless flags say otherwise
    if (!verb.count("--scene")) so.input.scene = state->frame->scene;
    if (!verb.count("--frame")) so.input.frame = state->frame->frame;
    if (!verb.count("--camera")) so.input.camera = state->frame->camera;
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
