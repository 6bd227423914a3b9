// graspscope: engine/geometry/oriented_box.h
#pragma once

#include <Eigen/Core>
#include <array>

namespace graspscope {

/// A box with its own axes (columns of `axes`, orthonormal) and half extents along them.
struct OrientedBox {
  Eigen::Vector3f center = Eigen::Vector3f::Zero();
  Eigen::Matrix3f axes = Eigen::Matrix3f::Identity();
  Eigen::Vector3f halfExtent = Eigen::Vector3f::Zero();

  std::array<Eigen::Vector3f, 8> corners() const {
    std::array<Eigen::Vector3f, 8> c;
    for (int i = 0; i < 8; ++i) {
      const Eigen::Vector3f s((i & 1) ? 1.f : -1.f, (i & 2) ? 1.f : -1.f, (i & 4) ? 1.f : -1.f);
      c[i] = center + axes * s.cwiseProduct(halfExtent);
    }
    return c;
  }
  float radius() const { return halfExtent.norm(); }

  /// The box of axis-aligned bounds.
  static OrientedBox fromMinMax(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) {
    OrientedBox b;
    b.center = 0.5f * (lo + hi);
    b.halfExtent = 0.5f * (hi - lo);
    return b;
  }
};

}  // namespace graspscope
