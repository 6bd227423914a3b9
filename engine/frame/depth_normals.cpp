// graspscope: engine/frame/depth_normals.cpp
#include "engine/frame/depth_normals.h"

#include <Eigen/Geometry>
#include <cmath>

namespace graspscope {

IcpTarget depthTarget(const RgbdFrame& f, int step, double maxJump) {
  const auto& k = f.intrinsics;
  const auto point = [&](int u, int v) -> Eigen::Vector3d {
    const double z = f.depth[static_cast<std::size_t>(v) * f.width + u] / f.factorDepth;
    return {(u - k.cx) * z / k.fx, (v - k.cy) * z / k.fy, z};
  };
  const auto has = [&](int u, int v) {
    return u >= 0 && v >= 0 && u < f.width && v < f.height &&
           f.depth[static_cast<std::size_t>(v) * f.width + u] > 0;
  };
  IcpTarget t;
  for (int v = 0; v < f.height; ++v)
    for (int u = 0; u < f.width; ++u) {
      if (!has(u, v)) continue;
      const Eigen::Vector3d p = point(u, v);
      t.points.push_back(p.cast<float>());
      Eigen::Vector3f n = Eigen::Vector3f::Zero();
      if (has(u - step, v) && has(u + step, v) && has(u, v - step) && has(u, v + step)) {
        const Eigen::Vector3d l = point(u - step, v), r = point(u + step, v),
                              up = point(u, v - step), down = point(u, v + step);
        const bool smooth =
            std::abs(l.z() - p.z()) < maxJump && std::abs(r.z() - p.z()) < maxJump &&
            std::abs(up.z() - p.z()) < maxJump && std::abs(down.z() - p.z()) < maxJump;
        const Eigen::Vector3d c = (r - l).cross(down - up);
        if (smooth && c.norm() > 0) {
          Eigen::Vector3d unit = c.normalized();
          if (unit.dot(p) > 0) unit = -unit;
          n = unit.cast<float>();
        }
      }
      t.normals.push_back(n);
    }
  return t;
}

}  // namespace graspscope
