// graspscope: app/session/detect_request.h — `graspscope detect` as a callable: one GSNet forward
// pass on a cloud (the plugin loaded on first use), with the optional collision filter. The verb
// and the Python module's detect() both call it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/gsnet/gsnet_api.h"
#include "io/formats/prediction_bundle.h"

namespace graspscope::app {

/// The flags of `graspscope detect` that shape the prediction.
struct DetectRequest {
  std::string model;  ///< weight file; "" or "default" = the shipped model
  std::size_t points = 15000;
  std::uint32_t seed = 0;
  bool collision = false, uniformSeeds = false, asSampled = false;
  double collisionVoxel = 0.01;
};

struct DetectResult {
  io::PredictionBundle bundle;  ///< GSNet's end_points (grasps after the collision filter)
  gsnet::ForwardStats stats;    ///< stage timings, graspable count
  gsnet::ModelInfo info;
  std::string modelPath;     ///< the weight file used
  std::size_t collided = 0;  ///< grasps the collision filter dropped
};

/// Refuses a request that cannot run (points outside [1024, 200000]) before anything loads.
void checkDetectRequest(const DetectRequest& request);

/// Runs GSNet on `cloud` (see networkInput for what a frame gives). Throws graspscope::Error
/// naming the weight file, or the plugin's places searched when it is missing.
DetectResult detectGrasps(const DetectRequest& request, const std::vector<Eigen::Vector3f>& cloud);

}  // namespace graspscope::app
