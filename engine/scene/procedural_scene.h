// graspscope: engine/scene/procedural_scene.h
#pragma once

#include "engine/cloud/point_cloud.h"

namespace graspscope {

/// Options for the built-in table-top scene.
struct TableTopOptions {
  float spacing = 0.003f;  ///< Sampling step on every surface, metres.
};

/// A deterministic table-top cloud built without any file: a 0.8 × 0.6 m table (z = 0, z up)
/// with a box, a cylinder, a sphere and a lying box on it. Colours are shaded material colours;
/// fields are "height" and the categorical "label" (0 = table, 1.. = objects).
/// It is the embedded default until synthetic GraspNet scenes exist, and the golden-test scene.
PointCloud makeTableTopScene(const TableTopOptions& options = {});

}  // namespace graspscope
