// graspscope: io/formats/prediction_bundle.h — what a GSNet forward pass produced, as an .npz whose
// keys are GSNet's end_points names (reference §6.5).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "engine/gsnet/end_points.h"

namespace graspscope::io {

class ArraySource;

/// A prediction bundle: GSNet's end_points (engine/gsnet/end_points.h) and where they came
/// from. Every array is optional; present ones must agree in size. Shapes are
/// GSNet's, with the batch dimension optional: point_clouds (B,N,3), objectness_score
/// (B,2,N) logits, graspness_score (B,N), xyz_graspable (B,M,3), view_score (B,M,300),
/// grasp_top_view_inds (B,M), grasp_score_pred (B,M,12,4), grasp_width_pred (B,M,12,4)
/// (width × 10, as GSNet regresses it), grasps (K,17).
///
/// Dumping one from graspness_implementation (after `end_points = net(batch)`):
///   import numpy as np
///   keys = ['point_clouds', 'objectness_score', 'graspness_score', 'xyz_graspable', 'view_score',
///           'grasp_top_view_inds', 'grasp_score_pred', 'grasp_width_pred']
///   out = {k: end_points[k].detach().cpu().numpy() for k in keys if k in end_points}
///   out['grasps'] = pred_decode(end_points)[0].detach().cpu().numpy()
///   np.savez('bundle.npz', **out)
struct PredictionBundle : gsnet::EndPoints {
  std::string source;  ///< the file (or "bundle" for arrays, the model for a prediction)
};

/// Reads a bundle; `batch` picks the sample when arrays carry a batch dimension. Throws
/// graspscope::Error naming "file[key]" for shapes that disagree or cannot be GSNet's.
PredictionBundle readPredictionBundle(const std::string& path, int batch = 0);
/// The same from arrays held in memory (Python's end_points dict), with the same checks.
PredictionBundle readPredictionBundle(const ArraySource& arrays, int batch = 0);

/// One end_points array as writePredictionBundle stores it: float32 (`f32`) or, for the
/// grasps, float64 (`f64`); the other vector is empty.
struct BundleArray {
  std::string key;
  std::vector<std::size_t> shape;
  std::vector<float> f32;
  std::vector<double> f64;
};

/// The arrays of a bundle with GSNet's key names and shapes (batch dimension 1), in file
/// order; absent or inconsistent parts are left out. The Python module's detect() returns them.
/// `forwardPass`: the bundle is a whole forward pass (detect), so the seed arrays and the grasps
/// are written even when no point was graspable, with M = 0 (xyz_graspable (1, 0, 3), ...,
/// grasps (0, 17)): a script indexes them as for any frame.
std::vector<BundleArray> bundleArrays(const PredictionBundle& bundle, bool forwardPass = false);

/// Writes bundleArrays(bundle, forwardPass) as an .npz, atomically.
void writePredictionBundle(const std::string& path, const PredictionBundle& bundle,
                           bool forwardPass = false);

}  // namespace graspscope::io
