// graspscope: app/grasp_requests.cpp
#include "app/grasp_requests.h"

#include <sstream>

#include "engine/core/error.h"
#include "engine/core/stage_timer.h"
#include "engine/grasp/grasp_nms.h"
#include "engine/graspness/graspness.h"
#include "io/dataset_grasps.h"
#include "io/graspnet_layout.h"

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

GraspGroup nmsGrasps(const GraspGroup& grasps, double translation, double rotationDeg) {
  if (!(translation >= 0) || !(rotationDeg >= 0))
    throw Error("--translation and --rotation-deg must be >= 0");
  const auto kept = graspNms(grasps, {translation, rotationDeg / 180.0 * 3.14159265358979323846});
  return subset(grasps, kept);
}

std::vector<GraspCollision> collideGrasps(const std::vector<Eigen::Vector3d>& scene,
                                          const GraspGroup& grasps, const CollisionFlags& flags,
                                          const GripperSpec& gripper) {
  if (!(flags.voxel > 0)) throw Error("--voxel must be > 0");
  StageTimer t("collision check");
  const ModelFreeCollisionDetector detector(scene, flags.voxel, gripper.detector);
  return detector.detect(grasps, flags.options());
}

GraspGroup labelsToGrasps(const std::string& root, int scene, int frame, const std::string& camera,
                          double friction) {
  requireDataset(root);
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
  if (camera != "kinect" && camera != "realsense")
    throw Error("--camera must be kinect or realsense, not '" + camera + "'");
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
