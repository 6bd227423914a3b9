// graspscope: app/session/grasp_flags.h — the grasp options shared by render, collide and later
// verbs.
#pragma once

#include <string>

#include "engine/cloud/point_cloud.h"
#include "engine/grasp/grasp_selection.h"
#include "engine/grasp/gripper.h"
#include "engine/scene/grasp_style.h"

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

/// Flags that choose and style the grasps drawn over a cloud.
struct GraspFlags {
  std::string path;         ///< --grasps G.npy
  std::string gripperPath;  ///< --gripper FILE.json (default: the embedded GraspNet gripper)
  std::size_t top = 50;
  std::size_t perObject = 0;  ///< --per-object K
  bool nms = false, noNms = false, collision = false, showCollided = false;
  bool allowFar = false;  ///< --allow-far-grasps
  double minScore = -1e300;
  std::string colormap = "graspnet", range;
  std::string verdicts;              ///< --verdicts V.npy
  std::string color, verdictFilter;  ///< --grasp-color, --verdict-filter (empty: defaults)

  CollisionFlags collide;

  void add(CLI::App& verb);
  bool enabled() const { return !path.empty(); }
  GripperSpec gripper() const;
  GraspStyle style() const;
};

}  // namespace graspscope::app
