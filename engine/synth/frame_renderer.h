// graspscope: engine/synth/frame_renderer.h — depth, colour and label images of a synthetic
// scene by ray casting, as a GraspNet camera would record them.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "engine/camera/pinhole.h"
#include "engine/cloud/point_cloud.h"
#include "engine/geometry/ray_caster.h"
#include "engine/synth/object_library.h"
#include "engine/synth/scene_layout.h"

namespace graspscope {

/// A scene ready to be filmed: the posed object meshes and the table, in the table frame.
class SyntheticScene {
 public:
  /// `library` must hold every model the layout uses (looked up by id).
  SyntheticScene(const std::vector<ObjectModel>& library, std::vector<PlacedObject> objects);
  const std::vector<PlacedObject>& objects() const { return objects_; }
  const ObjectModel& model(std::size_t objectIndex) const { return *models_[objectIndex]; }
  /// Ray caster over the posed objects (mesh index = object index) and the table (last).
  const RayCaster& caster() const { return caster_; }
  int tableMesh() const { return static_cast<int>(objects_.size()); }

 private:
  std::vector<PlacedObject> objects_;
  std::vector<const ObjectModel*> models_;
  RayCaster caster_;
};

/// Sensor imperfections for rendered depth; all off gives the exact ray-cast depth.
struct DepthNoise {
  bool enabled = false;
  double sigmaAt1m = 0.0025;   ///< axial noise σ (m) at 1 m, growing with depth²
  double grazingDropDeg = 78;  ///< no reading where the surface is seen more obliquely than this
  std::uint64_t seed = 1;
};

/// One rendered frame: row-major images of width × height.
struct RenderedFrame {
  int width = 0, height = 0;
  std::vector<std::uint16_t> depthMm;  ///< 0 = no reading
  std::vector<Rgb8> color;
  std::vector<std::uint8_t> label;  ///< model id + 1; 0 = table or nothing
};

/// Casts one ray through every pixel (u, v) — through the point that GraspNet's
/// back-projection maps pixel (u, v) to, so depth back-projects onto the meshes. label holds
/// model id + 1 (GraspNet's convention), 0 for the table and empty pixels.
RenderedFrame renderFrame(const SyntheticScene& scene, const PinholeIntrinsics& intrinsics,
                          const Eigen::Matrix4d& cameraToTable, const DepthNoise& noise = {});

}  // namespace graspscope
