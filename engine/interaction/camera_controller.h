// graspscope: engine/interaction/camera_controller.h — the viewer's camera navigation as pure
// functions of a small state, so mouse handling is testable without a window or GL.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>

#include "engine/camera/pinhole.h"
#include "engine/camera/view_spec.h"
#include "engine/cloud/point_cloud.h"
#include "engine/geometry/oriented_box.h"

namespace graspscope {

/// How a left drag rotates the camera.
enum class NavigationStyle {
  Turntable,  ///< yaw about the world up, pitch about the camera's right axis, never rolls
  Arcball,    ///< free virtual-trackball rotation (may roll)
};

/// An orbiting camera: it looks at `target` from `distance` away with `orientation`.
///
/// Every operation is const and returns the new state; the window keeps one value and replaces
/// it on each input event. `toViewSpec()` gives the ViewSpec that the renderer, picking and
/// saved views use, so a view reached by navigation renders identically headless.
///
/// Intrinsics: a sensor view keeps its exact pinhole intrinsics through pan() and resize()
/// (both keep it a pinhole image of the same sensor, only shifted or rescaled). rotate(),
/// zoomToCursor(), orbitAround() and reset() switch to a field-of-view camera with the sensor's
/// vertical field of view, centred on the image, so orbiting pivots about the image centre
/// instead of the sensor's off-centre principal point. The switch is done without a jump at the
/// focal plane (see withoutIntrinsics()).
///
/// Depth range: when a scene sphere is set (withScene(), reset()), toViewSpec() chooses the
/// near and far planes that enclose it from wherever the eye is; without one, zNear and zFar
/// are used as they are.
struct CameraController {
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  double distance = 1.0;  ///< eye-to-target distance, > 0
  /// Camera-to-world rotation: columns are the camera's x (right), y (down), z (forward).
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d worldUp{0, 0, 1};  ///< unit; the turntable's yaw axis
  double fovYDeg = 45.0;             ///< used when there are no intrinsics
  std::optional<PinholeIntrinsics> intrinsics;
  int width = 1280;
  int height = 720;
  double zNear = 0.01;  ///< used when sceneRadius <= 0
  double zFar = 100.0;
  Eigen::Vector3d sceneCenter = Eigen::Vector3d::Zero();
  double sceneRadius = 0.0;  ///< > 0: near/far enclose this sphere

  /// The camera's axes in world coordinates.
  Eigen::Vector3d right() const { return orientation * Eigen::Vector3d::UnitX(); }
  Eigen::Vector3d down() const { return orientation * Eigen::Vector3d::UnitY(); }
  Eigen::Vector3d forward() const { return orientation * Eigen::Vector3d::UnitZ(); }
  Eigen::Vector3d eye() const { return target - distance * forward(); }

  /// The state that reproduces `view` (its eye, target, intrinsics, size and depth range).
  /// `worldUp` is normalised; it does not change the view, only how turntable rotation behaves.
  static CameraController fromViewSpec(const ViewSpec& view, const Eigen::Vector3d& worldUp);

  /// The sensor's own view: eye at the origin looking +z, image up = -y, exact intrinsics,
  /// pivoting `pivotDistance` in front of the sensor. Same depth range as sensorView().
  static CameraController sensor(const PinholeIntrinsics& intrinsics,
                                 const Eigen::Vector3d& worldUp = {0, -1, 0},
                                 double pivotDistance = 1.0);

  /// The camera as a ViewSpec; its `up` is the camera's -y axis, so any roll is kept.
  ViewSpec toViewSpec() const;

  /// Rotates about the target by a drag from `fromPixel` to `toPixel`. Turntable: one image
  /// width of horizontal drag is kTurntableRadiansPerWidth of yaw about worldUp, vertical drag
  /// pitches at the same rate per pixel, and the elevation stays within ±kMaxElevationDeg (the
  /// result has no roll). Arcball: both pixels are put on a virtual sphere filling the smaller
  /// image side and the scene turns by the rotation between them, so a drag back to the start
  /// undoes a drag.
  [[nodiscard]] CameraController rotate(NavigationStyle style, const Eigen::Vector2d& fromPixel,
                                        const Eigen::Vector2d& toPixel) const;

  /// Slides eye and target in the image plane so that what lies at the target's depth follows
  /// the cursor by `pixelDelta`.
  [[nodiscard]] CameraController pan(const Eigen::Vector2d& pixelDelta) const;

  /// Multiplies the distance by kZoomFactorPerStep^wheelSteps (positive steps come closer) and
  /// moves the camera so that the focal-plane point under `cursorPixel` stays under it.
  [[nodiscard]] CameraController zoomToCursor(double wheelSteps,
                                              const Eigen::Vector2d& cursorPixel) const;

  /// Double-click pivot: keeps the viewing direction and slides the eye in its own image plane
  /// so that `point` becomes the target on the image centre. The distance becomes the point's
  /// depth, so zoom speed suits the new pivot; a point behind the eye keeps the old distance.
  [[nodiscard]] CameraController orbitAround(const Eigen::Vector3d& point) const;

  /// Frames `box` with orbitView() around worldUp (front chosen as in frontFor()) and makes
  /// its bounding sphere the scene for the depth range.
  [[nodiscard]] CameraController reset(const OrientedBox& box, const OrbitParams& orbit = {}) const;
  [[nodiscard]] CameraController reset(const Aabb& bounds, const OrbitParams& orbit = {}) const;

  /// The same camera at another image size (intrinsics scaled as in resizeView()).
  [[nodiscard]] CameraController resize(int newWidth, int newHeight) const;

  /// Near and far planes enclose the sphere from now on.
  [[nodiscard]] CameraController withScene(const Eigen::Vector3d& center, double radius) const;
  [[nodiscard]] CameraController withScene(const Aabb& bounds) const;

  /// A field-of-view camera that matches this one at the focal plane: fovY from fy, and the
  /// target moved to the point that was on the image centre, so content at the target's depth
  /// stays where it was on screen (to within the fx/fy difference). Unchanged without intrinsics.
  [[nodiscard]] CameraController withoutIntrinsics() const;

  /// The point `depth` in front of the eye along the ray through `pixel`.
  Eigen::Vector3d pointAtDepth(const Eigen::Vector2d& pixel, double depth) const;
};

/// One image width of horizontal turntable drag turns the camera by this much (half a turn).
inline constexpr double kTurntableRadiansPerWidth = 3.14159265358979323846;
/// Turntable elevation limit, so the view never flips over the up axis.
inline constexpr double kMaxElevationDeg = 89.0;
/// Distance factor per wheel step.
inline constexpr double kZoomFactorPerStep = 0.85;

/// A horizontal "front" direction for orbit framing around `up`: the first of -y, -z, +x that
/// is not nearly parallel to `up`, made orthogonal to it. Z-up scenes get -y and sensor frames
/// (up -y) get -z, as CloudFrame's defaults do.
Eigen::Vector3d frontFor(const Eigen::Vector3d& up);

}  // namespace graspscope
