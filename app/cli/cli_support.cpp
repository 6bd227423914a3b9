// graspscope: app/cli/cli_support.cpp
#include "app/cli/cli_support.h"

#include "app/session/eval_flags.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "engine/core/error.h"
#include "engine/core/shard.h"
#include "io/dataset/graspnet_layout.h"

namespace graspscope::app {

CLI::Validator numberCheck(const std::string& rule, bool (*ok)(double), bool integer) {
  return CLI::Validator(
      [rule, ok, integer](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        const bool whole = !text.empty() && end == text.c_str() + text.size();
        const bool isInteger =
            whole && text.find_first_of(".eEnNiIxX") == std::string::npos && v == std::floor(v);
        if (!whole || !std::isfinite(v) || (integer && !isInteger) || !ok(v))
          return "must be " + rule + ", not '" + text + "'";
        return "";
      },
      "");  // the rule shows in the error; the help keeps its plain TYPE=DEFAULT
}

CLI::Validator nonNegativeInteger() {
  return numberCheck(
      "an integer >= 0", [](double v) { return v >= 0; }, true);
}
CLI::Validator positiveInteger() {
  return numberCheck(
      "an integer >= 1", [](double v) { return v >= 1; }, true);
}
CLI::Validator positiveNumber() {
  return numberCheck("a number > 0", [](double v) { return v > 0; });
}
CLI::Validator nonNegativeNumber() {
  return numberCheck("a number >= 0", [](double v) { return v >= 0; });
}
CLI::Validator finiteNumber() {
  return numberCheck("a finite number", [](double) { return true; });
}

CLI::Validator cameraName() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        if (text == "kinect" || text == "realsense") return "";
        return "must be kinect or realsense (GraspNet-1Billion's cameras), not '" + text + "'";
      },
      "");
}

void InputFlags::add(CLI::App& verb) {
  verb.add_option("INPUT", input,
                  "Frame folder (color.png, depth.png, meta.mat[, workspace_mask.png]), a dataset "
                  "root in the "
                  "GraspNet layout (with --scene/--frame/--camera), a .ply/.pcd/.npy cloud, or "
                  "builtin:tabletop")

      ->required();
  verb.add_option("--label", label,
                  "Label image of a frame folder (0 = background, v = model id + 1)");
  verb.add_flag("--no-mask", noMask,
                "Ignore the workspace mask (a frame folder's workspace_mask.png, an imported "
                "capture's workspace_mask/)");
  verb.add_flag("--drop-nan", dropNan,
                "Remove NaN/inf points of a cloud file instead of refusing it");
  verb.add_option("--field", fields,
                  "Attach a per-point field NAME=FILE.npy ((N,) or (N,1), one value per point)");
  verb.add_option("--scene", scene, "Dataset root input: scene id (scenes/scene_XXXX)")
      ->capture_default_str()
      ->check(nonNegativeInteger());
  verb.add_option("--frame", frame, "Dataset root input: frame (annotation) id")
      ->capture_default_str()
      ->check(nonNegativeInteger());
  verb.add_option("--camera", camera, "Dataset root input: kinect or realsense")
      ->capture_default_str()
      ->check(cameraName());
}

void addFrameBatchFlags(CLI::App& verb, FrameBatchFlags& f, const std::string& mode,
                        const std::string& outputs) {
  verb.add_option("--scenes", f.scenes, "With " + mode + ": scenes A:B (B excluded) or one id");
  verb.add_option("--frames", f.frames, "With " + mode + ": frames A:B (B excluded) or one id");
  verb.add_flag("--resume", f.resume, "With " + mode + ": keep " + outputs + " that already exist");
  verb.add_option("--shard", f.shard,
                  shardHelp("frames (scene by scene)", "") + " With " + mode + "; the " + outputs +
                      " are per frame, so no merge is needed.");
}

}  // namespace graspscope::app
