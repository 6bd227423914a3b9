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

ViewSpec orbitView(const OrientedBox& box, const CloudFrame& frame, const OrbitParams& orbit,
                   int width, int height) {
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
  Eigen::Vector3d center = box.center.cast<double>();
  v.up = up;
  const double radius = std::max(static_cast<double>(box.radius()), 1e-3);
  // Perspective makes a box's near corners spread further than its far ones, so a view aimed
  // at the box centre leaves one margin wide open. Alternate: find the smallest distance at
  // which all corners fit inside 4 % margins (bisection), then pan so that the projected
  // corners are centred; three rounds converge to well under a pixel.
  const auto placeAt = [&](double distance) {
    v.target = center;
    v.eye = center + distance * dir;
  };
  const auto projectedBounds = [&](Eigen::Vector2d& lo, Eigen::Vector2d& hi) {
    lo = Eigen::Vector2d::Constant(1e30);
    hi = Eigen::Vector2d::Constant(-1e30);
    for (const auto& c : box.corners()) {
      const auto px = projectToPixel(v, c.cast<double>());
      if (!px) return false;
      lo = lo.cwiseMin(*px);
      hi = hi.cwiseMax(*px);
    }
    return true;
  };
  const auto fits = [&](double distance) {
    placeAt(distance);
    for (const auto& c : box.corners())
      if ((worldToCamera(v) * c.cast<double>().homogeneous()).z() <= 1e-6) return false;
    Eigen::Vector2d lo, hi;
    return projectedBounds(lo, hi) && lo.x() >= 0.04 * width && hi.x() <= 0.96 * width &&
           lo.y() >= 0.04 * height && hi.y() <= 0.96 * height;
  };
  double distance = 3 * radius;
  for (int round = 0; round < 3; ++round) {
    double lo = 0.2 * radius, hi = 50.0 * radius;
    for (int i = 0; i < 40; ++i) {
      const double mid = 0.5 * (lo + hi);
      (fits(mid) ? hi : lo) = mid;
    }
    distance = hi;
    placeAt(distance);
    Eigen::Vector2d pLo, pHi;
    if (!projectedBounds(pLo, pHi)) break;
    const PinholeIntrinsics k = effectiveIntrinsics(v);
    const Eigen::Vector2d offset = 0.5 * (pLo + pHi) - Eigen::Vector2d(k.cx, k.cy);
    const Eigen::Matrix4d m = worldToCamera(v);
    const Eigen::Vector3d camX = m.block<1, 3>(0, 0).transpose(),
                          camY = m.block<1, 3>(1, 0).transpose();
    center += camX * (offset.x() * distance / k.fx) + camY * (offset.y() * distance / k.fy);
  }
  placeAt(orbit.distanceScale * distance);
  fitDepthRange(v, box);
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

ViewSpec fitView(const ViewSpec& view, int width, int height) {
  if (!view.intrinsics) return resizeView(view, width, height);
  ViewSpec v = view;
  const double s =
      std::min(static_cast<double>(width) / view.width, static_cast<double>(height) / view.height);
  PinholeIntrinsics& k = *v.intrinsics;
  k.fx *= s;
  k.fy *= s;
  k.cx = (k.cx + 0.5) * s - 0.5 + 0.5 * (width - s * view.width);
  k.cy = (k.cy + 0.5) * s - 0.5 + 0.5 * (height - s * view.height);
  k.width = width;
  k.height = height;
  v.width = width;
  v.height = height;
  return v;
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

void fitDepthRange(ViewSpec& view, const OrientedBox& box) {
  const Eigen::Matrix4d m = worldToCamera(view);
  double zmin = 1e30, zmax = -1e30;
  for (const auto& c : box.corners()) {
    const double z = (m * c.cast<double>().homogeneous()).z();
    zmin = std::min(zmin, z);
    zmax = std::max(zmax, z);
  }
  const double span = std::max(zmax - zmin, 1e-3);
  view.zFar = std::max(zmax + span, 1.0);
  view.zNear = std::max(std::min(zmin - 0.5 * span, view.zFar * 0.5), view.zFar * 1e-4);
}

}  // namespace graspscope
