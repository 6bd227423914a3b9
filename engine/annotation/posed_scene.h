// graspscope: engine/annotation/posed_scene.h — posed object meshes held against a captured
// depth image: the label image they give, the pixels where a mesh stands in front of what the
// camera saw (a wrong pose), and poses that put an object under the table or inside another.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/frame/rgbd_frame.h"
#include "engine/geometry/mesh.h"

namespace graspscope {

/// One posed model.
struct PosedMesh {
  int modelId = 0;
  const Mesh* mesh = nullptr;                              ///< model frame, metres
  Eigen::Matrix4d toCamera = Eigen::Matrix4d::Identity();  ///< model → camera
};

/// What the posed meshes make of a frame, row-major like its images.
struct PosedSceneImages {
  std::vector<std::uint8_t> label;   ///< model id + 1 where a mesh is seen, 0 elsewhere
  std::vector<std::int16_t> object;  ///< index into the posed meshes, −1 where none
  /// 1 where the nearest mesh lies more than `tolerance` in front of the observed depth: the
  /// camera saw through it, so the pose is off (drawn red by the tool).
  std::vector<std::uint8_t> conflict;
  std::vector<std::size_t> explained,
      conflicts;  ///< per object: pixels within tolerance, in conflict
};

/// Casts GraspNet's pixel rays (reference §1.8) at the posed meshes. A pixel takes the label of
/// the nearest mesh unless the capture saw something more than `tolerance` in front of it (an
/// occluder nobody posed); pixels without depth take the mesh's label, as the published label
/// images cover the sensor's holes. Throws graspscope::Error when a model id exceeds 254 (the
/// label image is 8-bit).
PosedSceneImages renderPosedScene(const std::vector<PosedMesh>& objects, const RgbdFrame& capture,
                                  double tolerance = 0.01);

/// A pose the tool allows but flags.
struct PoseIssue {
  std::size_t object = 0;
  std::string what;  ///< "12 mm under the table", "6 % inside object 2 (model 005)"
};

/// Objects whose lowest vertex is over `belowTolerance` under the table (z = 0 of
/// `cameraToTable`), and objects with over `insideShare` of their surface samples inside another
/// (both closed meshes). Poses are model → camera.
std::vector<PoseIssue> poseIssues(const std::vector<PosedMesh>& objects,
                                  const Eigen::Matrix4d& cameraToTable,
                                  double belowTolerance = 0.003, double insideShare = 0.02);

}  // namespace graspscope
