// graspscope: engine/grasp/grasp_grid.cpp
#include "engine/grasp/grasp_grid.h"

#include <Eigen/Geometry>
#include <cmath>

namespace graspscope {

std::vector<Eigen::Vector3f> generateViews(int n, ViewPrecision precision) {
  std::vector<Eigen::Vector3f> views(static_cast<std::size_t>(n));
  const double phi = (std::sqrt(5.0) - 1.0) / 2.0;
  for (int i = 0; i < n; ++i) {
    if (precision == ViewPrecision::GraspNetApiFloat32) {
      // NumPy float32 arrays combined with Python/NumPy float scalars stay float32 at every
      // step, in this order: (2·i + 1)/n − 1, and ((2·i)·π)·φ inside cos/sin.
      const float idx = static_cast<float>(i);
      const float z = (2.f * idx + 1.f) / static_cast<float>(n) - 1.f;
      const float a = ((2.f * idx) * static_cast<float>(M_PI)) * static_cast<float>(phi);
      const float r = std::sqrt(1.f - z * z);
      views[i] = Eigen::Vector3f(r * std::cos(a), r * std::sin(a), z);
    } else {
      const double z = (2.0 * i + 1.0) / n - 1.0;
      const double a = 2.0 * i * M_PI * phi;
      const double r = std::sqrt(1.0 - z * z);
      views[i] = Eigen::Vector3d(r * std::cos(a), r * std::sin(a), z).cast<float>();
    }
  }
  return views;
}

Eigen::Matrix3f viewpointToMatrix(const Eigen::Vector3d& towards, double angle) {
  // Same order as the reference: y from the raw `towards`, then both normalised.
  Eigen::Vector3d y(-towards.y(), towards.x(), 0.0);
  if (y.norm() == 0.0) y = Eigen::Vector3d(0, 1, 0);
  const Eigen::Vector3d x = towards / towards.norm();
  y /= y.norm();
  const Eigen::Vector3d z = x.cross(y);
  Eigen::Matrix3d r2;
  r2.col(0) = x;
  r2.col(1) = y;
  r2.col(2) = z;
  Eigen::Matrix3d r1;
  r1 << 1, 0, 0, 0, std::cos(angle), -std::sin(angle), 0, std::sin(angle), std::cos(angle);
  return (r2 * r1).cast<float>();
}

}  // namespace graspscope
