// graspscope: engine/camera/view_fit.cpp
#include "engine/camera/view_fit.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace graspscope {

ViewSpec fitViewToContent(const ViewSpec& view, const std::vector<Eigen::Vector3d>& content,
                          const PixelRect& area, double margin) {
  // A pinhole projects camera point (x, y, z) to (fx·x/z + cx, fy·y/z + cy): framing is only a
  // scale and shift of the normalised coordinates (x/z, y/z), exact and with no iteration.
  const Eigen::Matrix4d toCamera = worldToCamera(view);
  double lo[2] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  double hi[2] = {-lo[0], -lo[1]};
  std::size_t inFront = 0;
  for (const auto& p : content) {
    const Eigen::Vector4d c = toCamera * p.homogeneous();
    if (!(c.z() > view.zNear)) continue;
    const double n[2] = {c.x() / c.z(), c.y() / c.z()};
    for (int a = 0; a < 2; ++a) {
      lo[a] = std::min(lo[a], n[a]);
      hi[a] = std::max(hi[a], n[a]);
    }
    ++inFront;
  }
  const double spanX = hi[0] - lo[0], spanY = hi[1] - lo[1];
  if (inFront < 2 || (spanX <= 0 && spanY <= 0)) return view;

  const PinholeIntrinsics k = effectiveIntrinsics(view);
  const double aspect = k.fy / k.fx;  // keep the pixels' shape
  const double w = (area.x1 - area.x0) * (1 - 2 * margin),
               h = (area.y1 - area.y0) * (1 - 2 * margin);
  const double fxByWidth = spanX > 0 ? w / spanX : std::numeric_limits<double>::infinity();
  const double fxByHeight =
      spanY > 0 ? h / (spanY * aspect) : std::numeric_limits<double>::infinity();
  const double fx = std::min(fxByWidth, fxByHeight), fy = fx * aspect;
  ViewSpec v = view;
  PinholeIntrinsics fitted = k;
  fitted.fx = fx;
  fitted.fy = fy;
  // Centre the content's box on the area's centre (pixel centres sit at u + 0.5).
  fitted.cx = 0.5 * (area.x0 + area.x1) - 0.5 - fx * 0.5 * (lo[0] + hi[0]);
  fitted.cy = 0.5 * (area.y0 + area.y1) - 0.5 - fy * 0.5 * (lo[1] + hi[1]);
  fitted.width = view.width;
  fitted.height = view.height;
  v.intrinsics = fitted;
  return v;
}

}  // namespace graspscope
