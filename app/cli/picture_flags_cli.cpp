// graspscope: app/cli/picture_flags_cli.cpp — the flags that fill a picture request
// (PictureFlags, GraspFlags, CollisionFlags, LandscapeFlags of app/session/): render and view.
#include <CLI/CLI.hpp>

#include "app/cli/cli_support.h"
#include "app/session/grasp_flags.h"
#include "app/session/landscape_picture.h"
#include "app/session/picture_flags.h"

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

void CollisionFlags::add(CLI::App& verb) {
  verb.add_option("--voxel", voxel, "Collision check: voxel size of the down-sampled scene (m)")
      ->capture_default_str()
      ->check(positiveNumber());
  verb.add_option("--approach", approach, "Collision check: approach corridor behind the palm (m)")
      ->capture_default_str()
      ->check(nonNegativeNumber());
  verb.add_option("--threshold", threshold,
                  "Collision check: collide when scene voxels / gripper volume exceeds this")
      ->capture_default_str()
      ->check(nonNegativeNumber());
  verb.add_option(
          "--empty-threshold", emptyThreshold,
          "Collision check: empty when voxels between the fingers / their volume is below this")
      ->capture_default_str()
      ->check(nonNegativeNumber());
}

void GraspFlags::add(CLI::App& verb) {
  verb.add_option("--grasps", path,
                  "GraspGroup .npy (N x 17, float32 or float64) drawn over the cloud");
  verb.add_option("--top", top,
                  "Draw the K best grasps after NMS and the collision filter (0 = all)")
      ->capture_default_str()
      ->check(nonNegativeInteger());
  verb.add_flag("--nms", nms,
                "Apply grasp NMS first (0.03 m, 30 degrees, graspnetAPI semantics); the default "
                "unless --verdicts is given (the evaluator's own NMS decided those)");
  verb.add_flag("--no-nms", noNms, "Draw the grasps without grasp NMS");
  verb.add_option("--per-object", perObject,
                  "At most K grasps per object (after NMS, by score; GraspNet's evaluator keeps "
                  "10), so the top-K spread over the objects; 0 = no cap")
      ->capture_default_str()
      ->check(nonNegativeInteger());
  verb.add_flag("--allow-far-grasps", allowFar,
                "Draw grasps whose centres lie away from the cloud (refused by default: a file "
                "of another scene or frame), with a warning");
  verb.add_flag(
      "--collision", collision,
      "Drop grasps that collide with the scene (model-free detector of graspnet-baseline)");
  verb.add_flag("--show-collided", showCollided,
                "With --collision: draw collided grasps in a distinct colour instead");
  verb.add_option("--min-score", minScore, "Drop grasps scoring below this")->check(finiteNumber());
  verb.add_option("--grasp-colormap", colormap,
                  "Colormap of grasp scores (default graspnet: red good, blue bad)");
  verb.add_option("--grasp-range", range,
                  "Score range MIN:MAX of the grasp colormap, e.g. 0:1 like graspnetAPI's figures "
                  "(default auto: the shown grasps' min to max)");
  verb.add_option("--verdicts", verdicts,
                  "Verdicts of these grasps written by graspscope eval "
                  "(verdicts/scene_XXXX/<camera>/NNNN.npy): colours grasps by verdict");
  verb.add_option("--grasp-color", color,
                  "score (through --grasp-colormap), friction (ground truth: mu = 1.1 - score, "
                  "the smallest friction that closes the grasp; lower is better) or verdict "
                  "(default with --verdicts)");
  verb.add_option("--verdict-filter", verdictFilter,
                  "With --verdicts, show only: evaluated (default: the frame's top-50), all, "
                  "success, failed, collision, empty, no-contact, no-force-closure, removed, nms, "
                  "object-cap, top-k, width-clipped");
  verb.add_option("--gripper", gripperPath,

                  "Gripper dimensions JSON (default: assets/grippers/graspnet.json)");
  collide.add(verb);
}

void LandscapeFlags::add(CLI::App& verb) {
  verb.add_option(
      "--landscape", at,
      "Draw the 300-view graspness landscape of a dataset point: POINT_INDEX (into the drawn "
      "cloud) or x,y,z (camera frame, m)");
  verb.add_option("--landscape-json", json,
                  "Also write the landscape (views, graspness, 12x4 tables) as JSON");
  verb.add_option("--landscape-closeup", closeup,
                  "Close-up PNG of the sphere alone (default: OUT_closeup.png)");
  verb.add_option("--landscape-radius", radius, "Sphere radius (m)")
      ->capture_default_str()
      ->check(positiveNumber());
}

}  // namespace graspscope::app
