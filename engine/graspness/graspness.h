// graspscope: engine/graspness/graspness.h — the GSNet paper's graspness (§3.2, Eq. 3–5) from
// GraspNet labels: point-wise (how many of a point's 14,400 grasps are feasible) and
// view-wise (how many of one view's 48), computed as graspness_implementation does.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string_view>
#include <vector>

namespace graspscope {

/// How a set of grasps is summarised (paper Tab. 5). FeasibleRatio is the paper's graspness:
/// the fraction of grasps with 0 < μ ≤ threshold and no collision. MeanScore and MaxScore
/// grade each feasible grasp by 1.1 − μ (graspnetAPI's GT score; 0 when infeasible) and take
/// the mean or the maximum.
enum class GraspnessMeasure { FeasibleRatio, MeanScore, MaxScore };
bool parseGraspnessMeasure(std::string_view name, GraspnessMeasure& out);

/// Summary of n grasps: scores μ (−1 = none) and, when not null, collision flags.
double graspSetGraspness(const float* scores, const std::uint8_t* collision, std::size_t n,
                         double friction, GraspnessMeasure measure);

/// The largest friction coefficient GraspNet grades (its evaluation scans μ = 1.2 … 0.2).
constexpr double kMaxFriction = 1.2;

/// True for a friction threshold graspness can be computed with: 0 < μ ≤ kMaxFriction. At
/// μ ≤ 0 no grasp counts and every frame would be written as zeros that read as truth.
inline bool isValidFriction(double friction) {
  return friction > 0.0 && friction <= kMaxFriction;  // false for NaN too
}

/// GraspNet's label points lie about 5 mm apart on each model: a point farther than this from
/// every label point (a table point, a point off the models) has no ground truth of its own.
constexpr double kGroundTruthReach = 0.005;

/// How far a point may lie from its nearest label point and still take that point's labels:
/// kGroundTruthReach, or the labels' own spacing where they are sparser (synthetic datasets
/// are labelled at 12–20 mm), since a surface point can sit that far between two of them.
inline double groundTruthReach(double labelSpacing) {
  return labelSpacing > kGroundTruthReach ? labelSpacing : kGroundTruthReach;
}

/// Point-wise graspness of label points: for each of `points` points (14,400 grasps each,
/// GraspNet order), the measure over all its grasps. The reference script uses friction 0.8 and
/// the scene collision labels; the paper's object-level variant passes no collision.
void labelPointGraspness(const float* scores, const std::uint8_t* collision, std::size_t points,
                         double friction, GraspnessMeasure measure, double* out);

/// Min–max normalisation over a frame; a constant frame becomes all zeros (returns false).
bool normalizeMinMax(std::vector<double>& values);

/// GSNet's view re-indexing (reference §6.7 step 2): for each template view j (camera frame),
/// the label view k whose rotation by the object's pose lands nearest to it.
std::vector<int> reindexViews(const Eigen::Matrix3d& objectToCamera,
                              const std::vector<Eigen::Vector3f>& templateViews);

/// View-wise graspness of one label point: for each template view j, the measure over the 48
/// grasps of label view viewIndex[j] (friction 0.6 and collisions zeroed in GSNet), then
/// per-point min–max normalisation with ε: (g − min) / (max − min + ε), in float32 like
/// GSNet's torch code.
std::vector<float> viewGraspness(const float* scores, const std::uint8_t* collision,
                                 const std::vector<int>& viewIndex, double friction,
                                 GraspnessMeasure measure, double epsilon = 1e-5);

}  // namespace graspscope
