// graspscope: app/cli/import_capture_verb.cpp — `graspscope import-capture --color C.png --depth
// D.png --intrinsics K --dataset ROOT --scene N`: a user's RGB-D capture as a GraspNet scene.
#include <cstdio>
#include <memory>

#include "app/cli/cli_support.h"
#include "app/cli/verbs.h"
#include "app/session/import_capture_request.h"

namespace graspscope::app {

void addImportCaptureVerb(CLI::App& root) {
  auto q = std::make_shared<ImportCaptureRequest>();
  auto scale = std::make_shared<double>(0);
  CLI::App* verb = root.add_subcommand(
      "import-capture",
      "Turn your own RGB-D capture into one camera of a GraspNet-1Billion scene: rgb/, depth/ "
      "(uint16 mm), meta/ (intrinsics, no objects yet), workspace_mask/ (the support plane and "
      "what stands on it), camK.npy, camera_poses.npy and cam0_wrt_table.npy (the table frame "
      "from the support plane); a sequence of frames with camera poses becomes one scene");
  verb->add_option("--color", q->colors, "Colour image (8-bit PNG); repeat once per frame")
      ->required();
  verb->add_option("--depth", q->depths,
                   "Depth image (16-bit PNG, or a (H, W) .npy) in the order of --color")
      ->required();
  verb->add_option("--intrinsics", q->intrinsics,
                   "K.json (fx, fy, cx, cy or a 3x3 K), a GraspNet meta.mat or a camK.npy")
      ->required();
  CLI::Option* scaleOption = verb->add_option(
      "--depth-scale", *scale,
      "Depth units per metre (1000 for millimetres; default: the intrinsics file's "
      "factor_depth, else 1000)");
  verb->add_option("--dataset", q->dataset, "Dataset root to write into (created if missing)")
      ->required();
  verb->add_option("--scene", q->scene, "Scene id (0-9999): scenes/scene_NNNN")->required();
  verb->add_option("--camera", q->camera, "kinect or realsense: the camera folder")
      ->capture_default_str();
  verb->add_option("--camera-poses", q->cameraPoses,
                   "(N, 4, 4) .npy of camera-to-world poses, one per frame (needed for N > 1)");
  verb->add_option("--workspace-height", q->workspace.above,
                   "Height above the table the workspace mask keeps (m)")
      ->capture_default_str();
  verb->callback([q, scale, scaleOption] {
    if (scaleOption->count()) q->depthScale = *scale;
    const ImportCaptureResult r = importCapture(*q);
    const auto& ws = r.firstFrame;
    std::printf(
        "%s: %d frame(s) %dx%d, fx %.1f fy %.1f cx %.1f cy %.1f, depth scale %g per metre; "
        "support plane %.3f m from the first camera (%zu of %zu points), table %.2f x %.2f m; "
        "workspace mask %.0f%% of the pixels; %d warning(s); %.1f s\n",
        r.cameraDir.c_str(), r.frames, r.width, r.height, r.intrinsics.fx, r.intrinsics.fy,
        r.intrinsics.cx, r.intrinsics.cy, r.depthScale, ws.cameraHeight, ws.planeInliers,
        ws.pointsWithDepth, ws.boundsMax.x() - ws.boundsMin.x(),
        ws.boundsMax.y() - ws.boundsMin.y(), 100 * r.meanMaskFraction, r.warnings, r.seconds);
  });
}

}  // namespace graspscope::app
