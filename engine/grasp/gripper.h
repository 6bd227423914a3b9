// graspscope: engine/grasp/gripper.h — gripper dimensions (data, loaded from assets/ by io/)
// and the gripper drawn for each grasp.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "engine/grasp/grasp.h"

namespace graspscope {

/// graspnetAPI's drawing gripper (plot_gripper_pro_max): thin fingers of fixed height; the
/// grasp's own height column is ignored when drawing.
struct DrawingGripper {
  double height = 0;       ///< along gripper z
  double fingerWidth = 0;  ///< finger thickness along y; also palm thickness along x
  double tailLength = 0;   ///< handle behind the palm
  double depthBase = 0;    ///< fingers start this far behind the grasp point
};

/// The gripper of GraspNet's evaluation collision check (reference §4.3 step 7).
struct EvalGripper {
  double height = 0;
  double fingerWidth = 0;
  double depthBase = 0;
  int emptyMinPoints = 0;  ///< fewer points between the fingers = empty grasp
  double cropMargin = 0;   ///< scene crop around each object's box
};

/// The model-free collision detector's gripper (reference §6.11): fingers of fixed length
/// ending at the tips.
struct DetectorGripper {
  double fingerWidth = 0;
  double fingerLength = 0;
};

/// Every gripper dimension graspscope uses, read from assets/grippers/*.json.
struct GripperSpec {
  std::string name;
  DrawingGripper drawing;
  EvalGripper evaluation;
  DetectorGripper detector;
  double maxWidth = 0;  ///< widths are clipped to [0, maxWidth] by evaluation and decoding
};

/// A triangle mesh with per-vertex colours.
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> triangles;
  std::vector<Eigen::Vector3d> colors;
};

/// The four-box gripper of one grasp exactly as plot_gripper_pro_max builds it (reference §2.5):
/// left finger, right finger, palm, tail; 32 vertices, 48 triangles, in that order, moved by
/// the grasp's rotation and translation. Colour `color`, or (score, 0, 1 − score).
TriangleMesh gripperMesh(const Grasp& grasp, const DrawingGripper& spec,
                         const std::optional<Eigen::Vector3d>& color = std::nullopt);

/// The same mesh in the gripper frame as an affine function of width and depth: vertex
/// v = base + width·perWidth + depth·perDepth. The GPU instances this template, so a drawn
/// gripper is the CPU mesh by construction.
struct GripperTemplate {
  std::vector<Eigen::Vector3f> base, perWidth, perDepth;
  std::vector<Eigen::Vector3i> triangles;
};
GripperTemplate gripperTemplate(const DrawingGripper& spec);

}  // namespace graspscope
