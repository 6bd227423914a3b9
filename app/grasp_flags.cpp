// graspscope: app/grasp_flags.cpp
#include "app/grasp_flags.h"

#include <memory>

#include "app/cli_support.h"
#include "engine/core/log.h"
#include "io/grasp_files.h"

namespace graspscope::app {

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

GripperSpec GraspFlags::gripper() const {
  return gripperPath.empty() ? io::defaultGripperSpec() : io::readGripperSpec(gripperPath);
}

GraspStyle GraspFlags::style() const {
  GraspStyle s;
  s.colormap = parseColormap(colormap);
  if (range.empty() || range == "auto") {
    s.autoRange = true;  // the scores present, stated in the legend's title
  } else {
    s.range = parseRange(range, "--grasp-range");
  }
  return s;
}

}  // namespace graspscope::app
