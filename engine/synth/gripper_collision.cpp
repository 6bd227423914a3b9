// graspscope: engine/synth/gripper_collision.cpp
#include "engine/synth/gripper_collision.h"

#include <cmath>

namespace graspscope {

GripperSweep::GripperSweep(const PointHashGrid& points, const EvalGripper& gripper, double maxWidth,
                           double maxDepth)
    : points_(points), g_(gripper), maxWidth_(maxWidth), maxDepth_(maxDepth) {}

namespace {
double sweptRadius(const EvalGripper& g, double maxWidth) {
  return std::hypot(maxWidth / 2 + g.fingerWidth, g.height / 2) + 1e-4;
}
}  // namespace

void GripperSweep::setPoint(const Eigen::Vector3f& point, int excludeOwner) {
  point_ = point;
  near_.clear();
  const double back = g_.depthBase + g_.fingerWidth, radius = sweptRadius(g_, maxWidth_);
  const double reach =
      std::hypot(std::max(back, maxDepth_) + 1e-4, radius);  // farthest reachable point
  const Eigen::Vector3d p = point.cast<double>();
  const float reach2 = static_cast<float>(reach * reach);
  points_.forEachCandidate(p - Eigen::Vector3d::Constant(reach),
                           p + Eigen::Vector3d::Constant(reach), [&](std::uint32_t i) {
                             if (owners_ && (*owners_)[i] == excludeOwner) return;
                             const Eigen::Vector3f q = points_.points()[i].cast<float>() - point;
                             if (q.squaredNorm() < reach2) near_.push_back(q);
                           });
}

void GripperSweep::setApproach(const Eigen::Vector3f& approach) {
  rel_.clear();
  const double back = g_.depthBase + g_.fingerWidth, radius = sweptRadius(g_, maxWidth_);
  const float r2 = static_cast<float>(radius * radius);
  for (const auto& q : near_) {
    const float x = q.dot(approach);
    if (x <= -back - 1e-4 || x >= maxDepth_ + 1e-4) continue;
    if ((q - x * approach).squaredNorm() >= r2) continue;
    rel_.push_back(q);
  }
}

void GripperSweep::setAngle(const Eigen::Matrix3f& r) {
  x_.resize(rel_.size());
  y_.resize(rel_.size());
  z_.resize(rel_.size());
  for (std::size_t i = 0; i < rel_.size(); ++i) {
    x_[i] = rel_[i].dot(r.col(0));
    y_[i] = rel_[i].dot(r.col(1));
    z_[i] = rel_[i].dot(r.col(2));
  }
}

bool GripperSweep::collides(double depth, double width) const {
  const double halfH = g_.height / 2, halfW = width / 2, outer = width / 2 + g_.fingerWidth;
  const double db = g_.depthBase, palmBack = g_.depthBase + g_.fingerWidth;
  for (std::size_t i = 0; i < x_.size(); ++i) {
    const double x = x_[i], y = y_[i], z = z_[i];
    if (!(z > -halfH && z < halfH)) continue;
    const double ay = std::fabs(y);
    const bool finger = x > -db && x < depth && ay > halfW && ay < outer;
    const bool palm = x > -palmBack && x < -db && ay < outer;
    if (finger || palm) return true;
  }
  return false;
}

}  // namespace graspscope
