// graspscope: app/session/grasp_requests.cpp
#include "app/session/grasp_requests.h"

#include <cmath>
#include <sstream>
#include <utility>

#include "app/session/request_parsing.h"
#include "engine/core/error.h"
#include "engine/core/stage_timer.h"
#include "engine/grasp/grasp_nms.h"
#include "engine/grasp/grasp_selection.h"
#include "engine/graspness/graspness.h"
#include "io/dataset/dataset_grasps.h"
#include "io/dataset/graspnet_layout.h"

namespace graspscope::app {
namespace {

std::string formatNumber(double v) {
  std::ostringstream text;
  text << v;
  return text.str();
}

void requireDataset(const std::string& root) {
  if (!io::GraspNetLayout::looksLikeDataset(root))
    throw Error(root, "is not a dataset root (no scenes/ folder)");
}

}  // namespace

void checkNmsThresholds(double translation, double rotationDeg) {
  if (!(translation >= 0) || !std::isfinite(translation))
    throw Error("--translation must be >= 0 (metres), not " + formatNumber(translation));
  if (!(rotationDeg >= 0 && rotationDeg <= 180))
    throw Error("--rotation-deg must be an angle in [0, 180] degrees, not " +
                formatNumber(rotationDeg));
}

GraspGroup nmsGrasps(const GraspGroup& grasps, double translation, double rotationDeg) {
  checkNmsThresholds(translation, rotationDeg);
  const auto kept = graspNms(grasps, {translation, rotationDeg / 180.0 * 3.14159265358979323846});
  return subset(grasps, kept);
}

std::vector<GraspCollision> collideGrasps(const std::vector<Eigen::Vector3d>& scene,
                                          const GraspGroup& grasps, const CollisionFlags& flags,
                                          const GripperSpec& gripper) {
  if (!(flags.voxel > 0) || !std::isfinite(flags.voxel)) throw Error("--voxel must be > 0");
  for (const auto& [name, value] :
       {std::pair{"--approach", flags.approach}, std::pair{"--threshold", flags.threshold},
        std::pair{"--empty-threshold", flags.emptyThreshold}})
    if (!(value >= 0) || !std::isfinite(value))
      throw Error(std::string(name) + " must be a number >= 0, not " + formatNumber(value));
  StageTimer t("collision check");
  const ModelFreeCollisionDetector detector(scene, flags.voxel, gripper.detector);
  return detector.detect(grasps, flags.options());
}

GraspGroup labelsToGrasps(const std::string& root, int scene, int frame, const std::string& camera,
                          double friction) {
  requireDataset(root);
  requireCamera(camera);
  if (scene < 0 || frame < 0)
    throw Error(std::string(scene < 0 ? "--scene" : "--frame") + " must be an id >= 0, not " +
                std::to_string(scene < 0 ? scene : frame));
  if (!isValidFriction(friction))
    throw Error("--friction must be in (0, 1.2] (a grasp is kept when 0 < mu <= friction), not " +
                std::to_string(friction));
  return io::loadFrameGrasps(io::GraspNetLayout(root), scene, camera, frame, friction);
}

io::GraspnessOptions graspnessOptions(double friction, const std::string& measure, bool objectLevel,
                                      const std::string& camera) {
  // Refused before anything is written: later renders read these files as the ground truth.
  if (!isValidFriction(friction))
    throw Error("--friction must be in (0, 1.2] (a grasp counts when 0 < mu <= friction), not " +
                formatNumber(friction));
  requireCamera(camera);
  io::GraspnessOptions o;
  o.friction = friction;
  o.sceneCollision = !objectLevel;
  if (!parseGraspnessMeasure(measure, o.measure))
    throw Error("--measure must be feasible, mean or max");
  return o;
}

io::FrameGraspness frameGraspness(const std::string& root, int scene, int frame,
                                  const std::string& camera, const io::GraspnessOptions& options) {
  requireDataset(root);
  const io::GraspNetLayout layout(root);
  const io::SceneGraspness sceneGraspness(layout, scene, options);
  return io::computeFrameGraspness(layout, sceneGraspness, camera, frame);
}

}  // namespace graspscope::app
