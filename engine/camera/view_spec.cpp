// graspscope: engine/camera/view_spec.cpp
#include "engine/camera/view_spec.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "engine/core/error.h"

namespace graspscope {

PinholeIntrinsics kinectIntrinsics() {
  return {631.55, 631.21, 638.43, 366.50, 1280, 720};
}
PinholeIntrinsics realsenseIntrinsics() {
  return {927.17, 927.37, 651.32, 349.62, 1280, 720};
}

ViewSpec sensorView(const PinholeIntrinsics& intrinsics) {
  ViewSpec v;
  v.eye = {0, 0, 0};
  v.target = {0, 0, 1};
  v.up = {0, -1, 0};
  v.intrinsics = intrinsics;
  v.width = intrinsics.width;
  v.height = intrinsics.height;
  v.zNear = 0.05;
  v.zFar = 20.0;
  return v;
}

ViewSpec orbitView(const Aabb& bounds, const CloudFrame& frame, const OrbitParams& orbit, int width,
                   int height) {
  ViewSpec v;
  v.width = width;
  v.height = height;
  const Eigen::Vector3d up = frame.up.cast<double>().normalized();
  Eigen::Vector3d front = frame.front.cast<double>();
  front = (front - front.dot(up) * up).normalized();
  const Eigen::Vector3d side = up.cross(front);
  const double az = orbit.azimuthDeg * M_PI / 180.0, el = orbit.elevationDeg * M_PI / 180.0;
  const Eigen::Vector3d dir =
      (std::cos(el) * (std::cos(az) * front + std::sin(az) * side) + std::sin(el) * up)
          .normalized();
  const Eigen::Vector3d center = bounds.center().cast<double>();
  const double radius = std::max(0.5 * bounds.extent().cast<double>().norm(), 1e-3);
  const double halfFov = 0.5 * v.fovYDeg * M_PI / 180.0 *
                         std::min(1.0, static_cast<double>(width) / std::max(height, 1));
  const double distance = orbit.distanceScale * radius / std::tan(halfFov);
  v.target = center;
  v.eye = center + distance * dir;
  v.up = up;
  fitDepthRange(v, bounds);
  return v;
}

PinholeIntrinsics effectiveIntrinsics(const ViewSpec& view) {
  if (view.intrinsics) return *view.intrinsics;
  const double f = 0.5 * view.height / std::tan(0.5 * view.fovYDeg * M_PI / 180.0);
  // cx = W/2 − 0.5 puts the optical axis on the image centre (pixel centres are at u + 0.5).
  return {f, f, 0.5 * view.width - 0.5, 0.5 * view.height - 0.5, view.width, view.height};
}

Eigen::Matrix4d worldToCamera(const ViewSpec& view) {
  const Eigen::Vector3d z = (view.target - view.eye).normalized();
  Eigen::Vector3d x = z.cross(view.up);
  if (x.norm() < 1e-9) x = z.unitOrthogonal();  // up parallel to the viewing axis
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = x.transpose();
  m.block<1, 3>(1, 0) = y.transpose();
  m.block<1, 3>(2, 0) = z.transpose();
  m.block<3, 1>(0, 3) = -(m.block<3, 3>(0, 0) * view.eye);
  return m;
}

Eigen::Matrix4d cameraToClip(const ViewSpec& view) {
  const PinholeIntrinsics k = effectiveIntrinsics(view);
  const double w = view.width, h = view.height, n = view.zNear, f = view.zFar;
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  // Window x = u + 0.5 (pixel centres), window y = h − (v + 0.5) (row 0 at the top).
  p(0, 0) = 2.0 * k.fx / w;
  p(0, 2) = 2.0 * (k.cx + 0.5) / w - 1.0;
  p(1, 1) = -2.0 * k.fy / h;
  p(1, 2) = 1.0 - 2.0 * (k.cy + 0.5) / h;
  p(2, 2) = (f + n) / (f - n);
  p(2, 3) = -2.0 * f * n / (f - n);
  p(3, 2) = 1.0;
  return p;
}

Eigen::Matrix4f viewProjection(const ViewSpec& view) {
  return (cameraToClip(view) * worldToCamera(view)).cast<float>();
}

std::optional<Eigen::Vector2d> projectToPixel(const ViewSpec& view, const Eigen::Vector3d& world) {
  const Eigen::Vector4d c = worldToCamera(view) * world.homogeneous();
  if (c.z() <= 0) return std::nullopt;
  const PinholeIntrinsics k = effectiveIntrinsics(view);
  return Eigen::Vector2d(k.fx * c.x() / c.z() + k.cx, k.fy * c.y() / c.z() + k.cy);
}

ViewSpec resizeView(const ViewSpec& view, int width, int height) {
  ViewSpec v = view;
  v.width = width;
  v.height = height;
  if (v.intrinsics) {
    const double sx = static_cast<double>(width) / view.width,
                 sy = static_cast<double>(height) / view.height;
    PinholeIntrinsics& k = *v.intrinsics;
    k.fx *= sx;
    k.fy *= sy;
    k.cx = (k.cx + 0.5) * sx - 0.5;
    k.cy = (k.cy + 0.5) * sy - 0.5;
    k.width = width;
    k.height = height;
  }
  return v;
}

void fitDepthRange(ViewSpec& view, const Aabb& bounds) {
  const Eigen::Matrix4d m = worldToCamera(view);
  double zmin = 1e30, zmax = -1e30;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d corner((i & 1 ? bounds.max : bounds.min).x(),
                                 (i & 2 ? bounds.max : bounds.min).y(),
                                 (i & 4 ? bounds.max : bounds.min).z());
    const double z = (m * corner.homogeneous()).z();
    zmin = std::min(zmin, z);
    zmax = std::max(zmax, z);
  }
  const double span = std::max(zmax - zmin, 1e-3);
  view.zFar = std::max(zmax + span, 1.0);
  view.zNear = std::max(std::min(zmin - 0.5 * span, view.zFar * 0.5), view.zFar * 1e-4);
}

}  // namespace graspscope
