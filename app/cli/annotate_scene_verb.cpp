// graspscope: app/cli/annotate_scene_verb.cpp — `graspscope annotate-scene ROOT --scene N
// --camera C`: pose objects from models/ on a captured scene and write it as GraspNet does.
#include <cstdio>
#include <memory>

#include "app/cli/cli_support.h"
#include "app/cli/verbs.h"
#include "app/session/annotation_picture.h"
#include "app/session/scene_annotation_script.h"
#include "engine/core/error.h"

namespace graspscope::app {

void addAnnotateSceneVerb(CLI::App& root) {
  auto q = std::make_shared<AnnotateSceneRequest>();
  auto script = std::make_shared<std::string>(), picture = std::make_shared<std::string>();
  auto width = std::make_shared<int>(1280);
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
  verb->add_option("--width", *width, "Width of --picture in pixels")->capture_default_str();
  verb->callback([q, script, picture, width] {
    if (script->empty())
      throw Error(
          "annotate-scene: the annotation window is not built yet; give --script "
          "S.json (see --help for its actions)");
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
