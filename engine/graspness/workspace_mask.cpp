// graspscope: engine/graspness/workspace_mask.cpp
#include "engine/graspness/workspace_mask.h"

#include "engine/core/error.h"

namespace graspscope {

std::vector<std::uint8_t> workspaceMask(const RgbdFrame& f, const Eigen::Matrix4d& t,
                                        double outlier) {
  if (f.label.empty()) throw Error(f.source, "the workspace mask needs the frame's label image");
  const std::size_t n = f.pixelCount();
  std::vector<Eigen::Vector3d> table(n);
  const auto& k = f.intrinsics;
  const Eigen::Matrix3d r = t.topLeftCorner<3, 3>();
  const Eigen::Vector3d o = t.topRightCorner<3, 1>();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  bool any = false;
  for (int v = 0; v < f.height; ++v) {
    for (int u = 0; u < f.width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * f.width + u;
      // The same float64 expressions as create_point_cloud_from_depth_image.
      const double z = static_cast<double>(f.depth[i]) / f.factorDepth;
      const Eigen::Vector3d p((static_cast<double>(u) - k.cx) * z / k.fx,
                              (static_cast<double>(v) - k.cy) * z / k.fy, z);
      table[i] = r * p + o;
      if (f.label[i] > 0) {
        lo = lo.cwiseMin(table[i]);
        hi = hi.cwiseMax(table[i]);
        any = true;
      }
    }
  }
  if (!any) throw Error(f.source, "the label image has no foreground pixels: no workspace to keep");
  lo.array() -= outlier;
  hi.array() += outlier;
  std::vector<std::uint8_t> mask(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d& p = table[i];
    mask[i] = (p.x() > lo.x() && p.x() < hi.x() && p.y() > lo.y() && p.y() < hi.y() &&
               p.z() > lo.z() && p.z() < hi.z())
                  ? 1
                  : 0;
  }
  return mask;
}

std::vector<std::uint8_t> graspnetFrameMask(const RgbdFrame& f, const Eigen::Matrix4d& t,
                                            double outlier) {
  std::vector<std::uint8_t> mask = workspaceMask(f, t, outlier);
  for (std::size_t i = 0; i < mask.size(); ++i)
    mask[i] = mask[i] && f.depth[i] > 0;
  return mask;
}

}  // namespace graspscope
