// graspscope: engine/synth/scene_collision.cpp
#include "engine/synth/scene_collision.h"

#include <algorithm>
#include <cmath>

#include "engine/synth/gripper_collision.h"

namespace graspscope {
namespace {

std::vector<Eigen::Vector3d> flatten(const std::vector<std::vector<Eigen::Vector3f>>& objects,
                                     std::vector<int>& owners) {
  std::vector<Eigen::Vector3d> all;
  for (std::size_t i = 0; i < objects.size(); ++i)
    for (const auto& p : objects[i]) {
      all.push_back(p.cast<double>());
      owners.push_back(static_cast<int>(i));
    }
  return all;
}

}  // namespace

double gripperLowestZ(const EvalGripper& g, const Eigen::Vector3d& p, const Eigen::Matrix3d& r,
                      double depth, double width) {
  // Boxes in gripper coordinates (centre, half extents): two fingers and the palm.
  const double h = g.height / 2, f = g.fingerWidth;
  const Eigen::Vector3d fingerHalf((depth + g.depthBase) / 2, f / 2, h);
  const double fingerX = (depth - g.depthBase) / 2;
  const Eigen::Vector3d centres[3] = {{fingerX, -(width / 2 + f / 2), 0},
                                      {fingerX, width / 2 + f / 2, 0},
                                      {-(g.depthBase + f / 2), 0, 0}};
  const Eigen::Vector3d halves[3] = {fingerHalf, fingerHalf, {f / 2, width / 2 + f, h}};
  double lowest = 1e30;
  for (int b = 0; b < 3; ++b) {
    double z = p.z() + r.row(2).dot(centres[b]);
    for (int k = 0; k < 3; ++k)
      z -= std::fabs(r(2, k)) * halves[b][k];
    lowest = std::min(lowest, z);
  }
  return lowest;
}

SceneCollisionLabeler::SceneCollisionLabeler(
    const std::vector<std::vector<Eigen::Vector3f>>& objectPoints, const EvalGripper& gripper,
    double maxWidth)
    : g_(gripper),
      maxWidth_(maxWidth),
      grid_(flatten(objectPoints, owners_), 0.01),
      views_(generateViews(kNumViews, ViewPrecision::GraspNetApiFloat32)) {}

void SceneCollisionLabeler::label(int objectIndex, const Eigen::Matrix4d& pose,
                                  const Eigen::Vector3f& point, const float* offsets,
                                  const std::uint8_t* self, std::uint8_t* out) const {
  const Eigen::Matrix3d rp = pose.topLeftCorner<3, 3>();
  const Eigen::Vector3d pTable = rp * point.cast<double>() + pose.topRightCorner<3, 1>();
  GripperSweep sweep(grid_, g_, maxWidth_);
  sweep.setOwners(&owners_);
  sweep.setPoint(pTable.cast<float>(), objectIndex);
  constexpr int kPerView = kNumAngles * kNumDepths;
  for (int v = 0; v < kNumViews; ++v) {
    // A view whose every grasp already hits the object itself needs no further test.
    bool allSelf = true;
    for (int k = 0; k < kPerView && allSelf; ++k)
      allSelf = self[v * kPerView + k] != 0;
    if (allSelf) {
      std::fill(out + v * kPerView, out + (v + 1) * kPerView, std::uint8_t{1});
      continue;
    }
    const Eigen::Vector3f approachObj = -views_[v];
    const Eigen::Vector3f approach = (rp * approachObj.cast<double>()).cast<float>();
    sweep.setApproach(approach);
    for (int a = 0; a < kNumAngles; ++a) {
      // The label's rotation in the object frame, carried into the table frame.
      const Eigen::Matrix3d r =
          rp * viewpointToMatrix(approachObj.cast<double>(), angleOfBin(a)).cast<double>();
      if (sweep.candidateCount()) sweep.setAngle(r.cast<float>());
      for (int d = 0; d < kNumDepths; ++d) {
        const int i = graspIndex(v, a, d);
        const double depth = depthOfBin(d), width = offsets[3 * i + 2];
        bool hit = self[i] != 0;
        hit = hit || gripperLowestZ(g_, pTable, r, depth, width) < 0.0;
        hit = hit || (sweep.candidateCount() && sweep.collides(depth, width));
        out[i] = hit ? 1 : 0;
      }
    }
  }
}

}  // namespace graspscope
