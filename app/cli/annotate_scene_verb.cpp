// graspscope: app/cli/annotate_scene_verb.cpp — `graspscope annotate-scene ROOT --scene N
// --camera C`: pose objects from models/ on a captured scene and write it as GraspNet does.
#include <cstdio>
#include <memory>

#include "app/cli/cli_support.h"
#include "app/cli/verbs.h"
#include "app/controller/scene_annotation_controller.h"
#include "app/session/annotation_picture.h"
#include "app/session/scene_annotation_script.h"
#include "engine/core/error.h"
#include "viewer/render/glfw_context.h"
#include "viewer/window/viewer_window.h"

namespace graspscope::app {

void addAnnotateSceneVerb(CLI::App& root) {
  auto q = std::make_shared<AnnotateSceneRequest>();
  auto script = std::make_shared<std::string>(), picture = std::make_shared<std::string>();
  auto width = std::make_shared<int>(1280), height = std::make_shared<int>(720);
  auto replay = std::make_shared<std::string>();
  auto hidden = std::make_shared<bool>(false);
  CLI::App* verb = root.add_subcommand(
      "annotate-scene",
      "Pose objects from models/ on a captured scene (graspscope import-capture): drop each "
      "on the table, slide, turn or move it, snap it onto the cloud with point-to-plane ICP, "
      "undo and redo without limit (autosaved to pose_annotation.json), carry the poses to "
      "every frame through the camera poses; \"write scene\" writes annotations/, "
      "object_id_list.txt, label/, meta/ and the collision labels");
  verb->add_option("ROOT", q->dataset, "Dataset root")->required();
  verb->add_option("--scene", q->scene, "Scene id")->capture_default_str();
  verb->add_option("--camera", q->camera, "kinect or realsense")->capture_default_str();
  verb->add_option("--script", *script,
                   "Run the actions of this script ({\"version\": 1, \"actions\": [...]}: add, "
                   "select, slide, turn, move, set_pose, snap, frame, refine_frame, remove, "
                   "undo, redo, write_scene) without a window");
  verb->add_option("--picture", *picture,
                   "After the script, draw the current frame as the tool shows it (the models "
                   "over the capture, red where the camera saw through a mesh) into this PNG");
  verb->add_option("--width", *width, "Width of the window (and of --picture) in pixels")
      ->capture_default_str();
  verb->add_option("--height", *height, "Height of the window in pixels")->capture_default_str();
  verb->add_option("--replay", *replay,
                   "Drive the window from this file: the script's actions and the viewer's "
                   "click, drag, key, scroll, move, wait, screenshot, save_layout and quit");
  verb->add_flag("--hidden", *hidden, "Do not show the window (with --replay: tests)");
  verb->callback([q, script, picture, width, height, replay, hidden] {
    if (script->empty()) {
      if (!picture->empty())
        throw Error("--picture goes with --script (the window takes screenshots)");
      if (!render::haveDisplay())
        throw Error(
            "no display (DISPLAY and WAYLAND_DISPLAY are unset): the annotation window needs "
            "one; run it under xvfb-run, or give --script S.json to work without it");
      if (*width < 320 || *height < 240 || *width > 8192 || *height > 8192)
        throw Error("--width and --height must be 320-8192 and 240-8192");
      SceneAnnotationWindowOptions o;
      o.request = *q;
      o.width = *width;
      o.height = *height;
      if (!replay->empty()) {
        o.replay = readAnnotationReplay(*replay);
        o.replaySource = *replay;
      }
      SceneAnnotationController controller(o);
      WindowOptions wo;
      wo.width = o.width;
      wo.height = o.height;
      wo.title = "graspscope annotate-scene: " + q->dataset;
      wo.visible = !*hidden;
      wo.continuous = !replay->empty();
      runViewerWindow(controller, wo);
      std::printf("%s: %zu object(s) posed, saved to %s\n", q->dataset.c_str(),
                  controller.annotation().poses().objects().size(),
                  controller.annotation().documentPath().c_str());
      return;
    }
    if (!replay->empty()) throw Error("--replay drives the window; give it without --script");
    if (!picture->empty()) checkAnnotationPicturePath(q->dataset, *picture);
    const auto actions = readSceneScript(*script);  // every action checked before any runs
    SceneAnnotation annotation(*q);
    std::printf("%s: scene %d, %s, %d frame(s), %zu object(s) posed so far\n", q->dataset.c_str(),
                q->scene, q->camera.c_str(), annotation.frames(),
                annotation.poses().objects().size());
    for (std::size_t i = 0; i < actions.size(); ++i) {
      try {
        std::printf("%s\n", runSceneAction(annotation, actions[i]).c_str());
      } catch (const Error& e) {
        throw Error(*script, "action " + std::to_string(i) + ": " + e.what());
      }
    }
    if (!picture->empty()) {
      writeSceneAnnotationPicture(annotation, *picture, *width);
      std::printf("wrote %s\n", picture->c_str());
    }
    for (const auto& issue : annotation.issues())
      std::printf("flagged: object %zu (model %03d): %s\n", issue.object,
                  annotation.poses().objects()[issue.object].modelId, issue.what.c_str());
  });
}

}  // namespace graspscope::app
