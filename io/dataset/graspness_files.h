// graspscope: io/dataset/graspness_files.h — ground-truth graspness of dataset frames, computed as
// graspness_implementation's generate_graspness.py does (reference §5), and its files
// graspness/scene_XXXX/<camera>/NNNN.npy.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/frame/rgbd_frame.h"
#include "engine/graspness/graspness.h"
#include "io/dataset/graspnet_layout.h"

namespace graspscope::io {

struct GraspnessOptions {
  double friction = 0.8;       ///< a grasp counts when 0 < μ ≤ friction
  bool sceneCollision = true;  ///< false: the paper's object-level variant (no collision labels)
  GraspnessMeasure measure = GraspnessMeasure::FeasibleRatio;
};

/// Label-point graspness of every object of a scene. It depends only on the scene, not on
/// the frame, so it is computed once per scene (streaming the label files) and reused.
class SceneGraspness {
 public:
  SceneGraspness(const GraspNetLayout& layout, int scene, const GraspnessOptions& options);
  struct Object {
    int modelId = 0;
    std::vector<Eigen::Vector3f> points;  ///< label points, object frame
    std::vector<double> graspness;        ///< per label point, in [0, 1]
  };
  const std::vector<Object>& objects() const { return objects_; }
  int scene() const { return scene_; }

 private:
  int scene_;
  std::vector<Object> objects_;
};

/// One frame's graspness: the GraspNet-masked cloud (depth > 0 and the workspace box, row
/// major) and, per point, the graspness of its nearest label point, min–max normalised.
struct FrameGraspness {
  RgbdFrame frame;                      ///< the loaded frame (its mask = the GraspNet mask)
  std::vector<std::int32_t> pixels;     ///< row-major pixel of each masked point
  std::vector<Eigen::Vector3f> points;  ///< camera frame
  std::vector<double> values;           ///< normalised graspness, one per point
  bool constant = false;                ///< every point had the same raw value (all zeros written)
};

FrameGraspness computeFrameGraspness(const GraspNetLayout& layout, const SceneGraspness& scene,
                                     const std::string& camera, int frame);

/// The graspness of a frame from its written file (graspness/scene_XXXX/<camera>/NNNN.npy) when
/// there is one that matches the masked cloud, otherwise computed on the fly.
FrameGraspness loadFrameGraspness(const GraspNetLayout& layout, int scene,
                                  const std::string& camera, int frame,
                                  const GraspnessOptions& options, bool* fromFile = nullptr);

/// The camera → table transform of a frame: cam0_wrt_table · camera_poses[frame].

Eigen::Matrix4d cameraToTable(const GraspNetLayout& layout, int scene, const std::string& camera,
                              int frame);

/// Writes values as a float64 (N, 1) array, atomically.
void writeGraspnessFile(const std::string& path, const std::vector<double>& values);
/// Reads a graspness file; throws unless it is (N, 1) or (N,) floats.
std::vector<double> readGraspnessFile(const std::string& path);

}  // namespace graspscope::io
