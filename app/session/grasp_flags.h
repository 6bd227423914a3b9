// graspscope: app/session/grasp_flags.h — the grasp options shared by render, collide and later
// verbs.
#pragma once

#include <string>

#include "engine/grasp/gripper.h"
#include "engine/grasp/model_free_collision.h"

namespace CLI {
class App;  // add() is defined in app/cli/
}

namespace graspscope::app {

/// Flags of the model-free collision check.
struct CollisionFlags {
  double voxel = 0.01, approach = 0.05, threshold = 0.01, emptyThreshold = 0.01;
  void add(CLI::App& verb);
  CollisionOptions options() const { return {approach, threshold, emptyThreshold}; }
};

/// The grasp inputs of a picture; how they are filtered and coloured are display settings
/// (PictureFlags::display).
struct GraspFlags {
  std::string path;             ///< --grasps G.npy
  std::string gripperPath;      ///< --gripper FILE.json (default: the embedded GraspNet gripper)
  bool allowFar = false;        ///< --allow-far-grasps
  std::string verdicts;         ///< --verdicts V.npy
  std::string compare;          ///< --compare B (a second run's dump folder or file)
  std::string compareVerdicts;  ///< --compare-verdicts (B's verdicts; else evaluated here)

  CollisionFlags collide;

  void add(CLI::App& verb);
  bool enabled() const { return !path.empty(); }
  GripperSpec gripper() const;
};

}  // namespace graspscope::app
