// graspscope: engine/interaction/camera_controller.cpp
#include "engine/interaction/camera_controller.h"

#include <algorithm>
#include <cmath>

#include "engine/core/error.h"

namespace graspscope {
namespace {

// Keeps zoom from collapsing the camera onto its target or sending it to infinity, where the
// view matrix loses precision.
constexpr double kMinDistance = 1e-6;
constexpr double kMaxDistance = 1e6;
constexpr double kPi = 3.14159265358979323846;

double degrees(double radians) {
  return radians * 180.0 / kPi;
}
double radians(double degrees) {
  return degrees * kPi / 180.0;
}

// The intrinsics the camera projects with, by the same formula the renderer uses.
PinholeIntrinsics intrinsicsOf(const CameraController& c) {
  ViewSpec v;
  v.fovYDeg = c.fovYDeg;
  v.intrinsics = c.intrinsics;
  v.width = c.width;
  v.height = c.height;
  return effectiveIntrinsics(v);
}

// The field-of-view camera with the same vertical focal length; the pose is unchanged, so
// callers re-place the camera as their operation needs.
CameraController asFieldOfView(const CameraController& c) {
  CameraController out = c;
  if (!c.intrinsics) return out;
  out.fovYDeg = degrees(2.0 * std::atan(0.5 * c.height / c.intrinsics->fy));
  out.intrinsics.reset();
  return out;
}

// Translates the camera (orientation and distance kept) so that `world` lands on `pixel` at
// camera depth `depth`.
CameraController placed(const CameraController& c, const Eigen::Vector3d& world,
                        const Eigen::Vector2d& pixel, double depth) {
  CameraController out = c;
  const Eigen::Vector3d eye = world - (c.pointAtDepth(pixel, depth) - c.eye());
  out.target = eye + c.distance * c.forward();
  return out;
}

Eigen::Quaterniond fromColumns(const Eigen::Vector3d& x, const Eigen::Vector3d& z) {
  Eigen::Matrix3d r;
  r.col(0) = x;
  r.col(1) = z.cross(x);
  r.col(2) = z;
  return Eigen::Quaterniond(r).normalized();
}

CameraController turntable(const CameraController& c, const Eigen::Vector2d& delta) {
  const Eigen::Vector3d up = c.worldUp.normalized();  // the field may be set by hand
  const Eigen::Vector3d f = c.forward();
  // The horizontal right axis; looking straight along the up axis it is undefined, so the
  // camera's own right axis, levelled, decides which way is which.
  Eigen::Vector3d right = f.cross(up);
  if (right.norm() < 1e-9) right = c.right() - c.right().dot(up) * up;
  if (right.norm() < 1e-12) right = up.unitOrthogonal();
  right.normalize();
  const Eigen::Vector3d heading = up.cross(right);

  // Elevation of the eye above the target: positive when the camera looks down.
  const double e0 = std::asin(std::clamp(-f.dot(up), -1.0, 1.0));
  const double limit = radians(kMaxElevationDeg);
  // A view already past the limit (a top view from a file) may move back, never further.
  const double e1 = std::clamp(e0 + kTurntableRadiansPerWidth * delta.y() / c.width,
                               std::min(e0, -limit), std::max(e0, limit));
  // Dragging right turns the scene with the cursor, so the camera goes the other way.
  const Eigen::AngleAxisd yaw(-kTurntableRadiansPerWidth * delta.x() / c.width, up);
  const Eigen::Vector3d newRight = yaw * right;
  const Eigen::Vector3d newForward = std::cos(e1) * (yaw * heading) - std::sin(e1) * up;

  CameraController out = c;
  out.orientation = fromColumns(newRight, newForward.normalized());
  return out;
}

CameraController arcball(const CameraController& c, const Eigen::Vector2d& from,
                         const Eigen::Vector2d& to) {
  const PinholeIntrinsics k = intrinsicsOf(c);
  const double radius = 0.5 * std::min(c.width, c.height);
  // Holroyd's sphere-plus-hyperbola mapping: continuous everywhere on the image, so a drag
  // leaving the sphere does not jump. The sphere bulges toward the viewer (camera -z).
  const auto onSphere = [&](const Eigen::Vector2d& p) {
    const double x = (p.x() - k.cx) / radius, y = (p.y() - k.cy) / radius;
    const double r2 = x * x + y * y;
    const double z = r2 <= 0.5 ? std::sqrt(1.0 - r2) : 0.5 / std::sqrt(r2);
    return Eigen::Vector3d(x, y, -z).normalized();
  };
  // The scene turns by q in camera coordinates, so the camera turns by q⁻¹ about the target.
  const Eigen::Quaterniond q = Eigen::Quaterniond::FromTwoVectors(onSphere(from), onSphere(to));
  CameraController out = c;
  out.orientation = (c.orientation * q.inverse()).normalized();
  return out;
}

}  // namespace

CameraController CameraController::fromViewSpec(const ViewSpec& view,
                                                const Eigen::Vector3d& worldUp) {
  const double d = (view.target - view.eye).norm();
  if (!(d > 0) || !std::isfinite(d)) throw Error("view spec: eye and target must differ");
  if (!(worldUp.norm() > 0)) throw Error("camera controller: world up must be non-zero");
  CameraController c;
  const Eigen::Matrix3d worldToCam = worldToCamera(view).block<3, 3>(0, 0);
  c.orientation = Eigen::Quaterniond(Eigen::Matrix3d(worldToCam.transpose())).normalized();
  c.target = view.target;
  c.distance = d;
  c.worldUp = worldUp.normalized();
  c.fovYDeg = view.fovYDeg;
  c.intrinsics = view.intrinsics;
  c.width = view.width;
  c.height = view.height;
  c.zNear = view.zNear;
  c.zFar = view.zFar;
  return c;
}

CameraController CameraController::sensor(const PinholeIntrinsics& intrinsics,
                                          const Eigen::Vector3d& worldUp, double pivotDistance) {
  CameraController c = fromViewSpec(sensorView(intrinsics), worldUp);
  c.distance = std::clamp(pivotDistance, kMinDistance, kMaxDistance);
  c.target = Eigen::Vector3d(0, 0, c.distance);
  c.fovYDeg = asFieldOfView(c).fovYDeg;  // what the view becomes once the user orbits
  return c;
}

ViewSpec CameraController::toViewSpec() const {
  ViewSpec v;
  v.eye = eye();
  v.target = target;
  v.up = -down();
  v.fovYDeg = fovYDeg;
  v.intrinsics = intrinsics;
  v.width = width;
  v.height = height;
  v.zNear = zNear;
  v.zFar = zFar;
  if (sceneRadius > 0) {
    // Margins of half a radius each side; a scene behind the eye still gets a valid range.
    const double zc = (sceneCenter - v.eye).dot(forward());
    v.zFar = std::max(zc + 1.5 * sceneRadius, 3.0 * sceneRadius);
    v.zNear = std::max(zc - 1.5 * sceneRadius, v.zFar * 1e-4);
  }
  return v;
}

CameraController CameraController::rotate(NavigationStyle style, const Eigen::Vector2d& fromPixel,
                                          const Eigen::Vector2d& toPixel) const {
  const CameraController c = withoutIntrinsics();
  if (style == NavigationStyle::Turntable) return turntable(c, toPixel - fromPixel);
  return arcball(c, fromPixel, toPixel);
}

CameraController CameraController::pan(const Eigen::Vector2d& pixelDelta) const {
  const PinholeIntrinsics k = intrinsicsOf(*this);
  // At depth `distance` one pixel spans distance/f in the image plane; the camera moves
  // against the drag so the scene follows the cursor.
  const Eigen::Vector3d shift(-pixelDelta.x() * distance / k.fx, -pixelDelta.y() * distance / k.fy,
                              0.0);
  CameraController out = *this;
  out.target += orientation * shift;
  return out;
}

CameraController CameraController::zoomToCursor(double wheelSteps,
                                                const Eigen::Vector2d& cursorPixel) const {
  const Eigen::Vector3d anchor = pointAtDepth(cursorPixel, distance);
  CameraController out = asFieldOfView(*this);
  out.distance =
      std::clamp(distance * std::pow(kZoomFactorPerStep, wheelSteps), kMinDistance, kMaxDistance);
  // The anchor stays on the (new) focal plane, so repeated zooms keep the same point fixed.
  return placed(out, anchor, cursorPixel, out.distance);
}

CameraController CameraController::orbitAround(const Eigen::Vector3d& point) const {
  CameraController out = asFieldOfView(*this);
  const double depth = (point - eye()).dot(forward());
  if (depth > kMinDistance) out.distance = std::min(depth, kMaxDistance);
  out.target = point;
  return out;
}

CameraController CameraController::reset(const OrientedBox& box, const OrbitParams& orbit) const {
  CloudFrame frame;
  frame.up = worldUp.cast<float>();
  frame.front = frontFor(worldUp).cast<float>();
  CameraController c = fromViewSpec(orbitView(box, frame, orbit, width, height), worldUp);
  return c.withScene(box.center.cast<double>(), std::max<double>(box.radius(), 1e-3));
}

CameraController CameraController::reset(const Aabb& bounds, const OrbitParams& orbit) const {
  return reset(OrientedBox::fromMinMax(bounds.min, bounds.max), orbit);
}

CameraController CameraController::resize(int newWidth, int newHeight) const {
  // A minimised window reports 0×0; keep the last usable size instead of dividing by zero.
  if (newWidth <= 0 || newHeight <= 0) return *this;
  ViewSpec v;
  v.intrinsics = intrinsics;
  v.width = width;
  v.height = height;
  v = resizeView(v, newWidth, newHeight);
  CameraController out = *this;
  out.intrinsics = v.intrinsics;
  out.width = newWidth;
  out.height = newHeight;
  return out;
}

CameraController CameraController::withScene(const Eigen::Vector3d& center, double radius) const {
  CameraController out = *this;
  out.sceneCenter = center;
  out.sceneRadius = radius;
  return out;
}

CameraController CameraController::withScene(const Aabb& bounds) const {
  return withScene(bounds.center().cast<double>(), 0.5 * bounds.extent().cast<double>().norm());
}

CameraController CameraController::withoutIntrinsics() const {
  if (!intrinsics) return *this;
  const CameraController fov = asFieldOfView(*this);
  const PinholeIntrinsics k = intrinsicsOf(fov);
  // What the sensor showed at the new image centre becomes the target there.
  const Eigen::Vector2d centre(k.cx, k.cy);
  return placed(fov, pointAtDepth(centre, distance), centre, distance);
}

Eigen::Vector3d CameraController::pointAtDepth(const Eigen::Vector2d& pixel, double depth) const {
  const PinholeIntrinsics k = intrinsicsOf(*this);
  const Eigen::Vector3d cam((pixel.x() - k.cx) / k.fx, (pixel.y() - k.cy) / k.fy, 1.0);
  return eye() + orientation * (depth * cam);
}

Eigen::Vector3d frontFor(const Eigen::Vector3d& up) {
  const Eigen::Vector3d u = up.normalized();
  for (const Eigen::Vector3d& candidate :
       {Eigen::Vector3d(0, -1, 0), Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(1, 0, 0)}) {
    const Eigen::Vector3d h = candidate - candidate.dot(u) * u;
    if (h.norm() > 0.5) return h.normalized();
  }
  return u.unitOrthogonal();  // unreachable for a unit `up`; keeps the function total
}

}  // namespace graspscope
