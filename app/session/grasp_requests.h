// graspscope: app/session/grasp_requests.h — the work of `nms`, `collide`, `labels-to-grasps` and
// `graspness` as functions of values, called by the verbs (which add the files) and by the
// Python module (which adds numpy), so both check the same things with the same messages.
#pragma once

#include <string>
#include <vector>

#include "app/session/grasp_flags.h"
#include "engine/grasp/grasp.h"
#include "engine/grasp/model_free_collision.h"
#include "io/dataset/graspness_files.h"

namespace graspscope::app {

/// Throws graspscope::Error naming --translation (>= 0 m) or --rotation-deg ([0, 180]).
void checkNmsThresholds(double translation, double rotationDeg);

/// graspnetAPI's grasp NMS: the kept grasps, score descending. Throws graspscope::Error for
/// negative thresholds.
GraspGroup nmsGrasps(const GraspGroup& grasps, double translation, double rotationDeg);

/// The model-free collision check of every grasp against `scene` (the input cloud's points as
/// doubles). Throws graspscope::Error for a voxel size that is not positive.
std::vector<GraspCollision> collideGrasps(const std::vector<Eigen::Vector3d>& scene,
                                          const GraspGroup& grasps, const CollisionFlags& flags,
                                          const GripperSpec& gripper);

/// graspnetAPI's loadGrasp of a dataset frame: 0 < μ <= friction, no scene collision.
GraspGroup labelsToGrasps(const std::string& root, int scene, int frame, const std::string& camera,
                          double friction);

/// The checked graspness parameters of `graspscope graspness` (friction, measure, object-level).
io::GraspnessOptions graspnessOptions(double friction, const std::string& measure, bool objectLevel,
                                      const std::string& camera);

/// Ground-truth point graspness of one dataset frame, the values `graspscope graspness` writes
/// (one per point of GraspNet's masked cloud, min–max normalised).
io::FrameGraspness frameGraspness(const std::string& root, int scene, int frame,
                                  const std::string& camera, const io::GraspnessOptions& options);

}  // namespace graspscope::app
