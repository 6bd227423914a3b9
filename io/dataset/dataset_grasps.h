// graspscope: io/dataset/dataset_grasps.h — ground-truth grasps of a dataset frame.
#pragma once

#include <string>

#include "engine/grasp/grasp.h"
#include "io/dataset/graspnet_layout.h"

namespace graspscope::io {

/// graspnetAPI's loadGrasp(sceneId, annId, '6d', camera, fric_coef_thresh): every labelled
/// grasp of every object of the scene, posed by this frame's annotation XML, kept when
/// 0 < μ ≤ friction and free of scene collision (when collision labels exist). Streams the
/// label files point batch by point batch.
GraspGroup loadFrameGrasps(const GraspNetLayout& layout, int scene, const std::string& camera,
                           int frame, double friction = 0.4);

}  // namespace graspscope::io
