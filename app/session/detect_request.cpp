// graspscope: app/session/detect_request.cpp
#include "app/session/detect_request.h"

#include "app/session/gsnet_plugin.h"
#include "engine/core/error.h"
#include "engine/grasp/model_free_collision.h"
#include "io/formats/grasp_files.h"

namespace graspscope::app {

void checkDetectRequest(const DetectRequest& r) {
  if (r.points < 1024 || r.points > 200000) throw Error("--points must be between 1024 and 200000");
}

DetectResult detectGrasps(const DetectRequest& r, const std::vector<Eigen::Vector3f>& cloud) {
  checkDetectRequest(r);
  DetectResult out;
  out.modelPath = resolveModelPath(r.model);
  out.info = describeModel(out.modelPath);
  gsnet::InferenceOptions opt;
  opt.points = r.points;
  opt.seed = r.seed;
  opt.uniformSeeds = r.uniformSeeds;
  opt.asSampled = r.asSampled;
  out.bundle = predictBundle(out.modelPath, cloud, opt, &out.stats);
  if (r.collision && !out.bundle.grasps.empty()) {
    // graspness_implementation's test-time filter: the model-free detector on the input
    // cloud (voxel 0.01, approach 0.05, threshold 0.01), collided grasps dropped.
    std::vector<Eigen::Vector3d> scene;
    scene.reserve(cloud.size());
    for (const auto& p : cloud)
      scene.push_back(p.cast<double>());
    const ModelFreeCollisionDetector detector(scene, r.collisionVoxel,
                                              io::defaultGripperSpec().detector);
    const auto verdicts = detector.detect(out.bundle.grasps);
    GraspGroup kept;
    for (std::size_t i = 0; i < verdicts.size(); ++i) {
      if (verdicts[i].collides)
        ++out.collided;
      else
        kept.push_back(out.bundle.grasps[i]);
    }
    out.bundle.grasps = std::move(kept);
  }
  return out;
}

}  // namespace graspscope::app
