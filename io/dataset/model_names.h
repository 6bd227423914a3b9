// graspscope: io/dataset/model_names.h — what legends call the objects of a GraspNet-layout
// dataset.
#pragma once

#include <string>

namespace graspscope::io {

/// The name of label value `label` of a frame (GraspNet's convention, reference §1.7:
/// 0 = background, v > 0 = model v − 1): the name a synthetic dataset wrote into
/// `models/NNN/textured.obj`'s header ("box_000"), otherwise the model's folder name
/// ("model 021"), which is all a GraspNet-1Billion root or a lone frame folder tells.
/// `datasetRoot` may be empty (a frame folder without models/).
std::string labelName(const std::string& datasetRoot, int label);

}  // namespace graspscope::io
