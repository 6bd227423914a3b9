// graspscope: engine/camera/view_spec.h
#pragma once

#include <Eigen/Core>
#include <optional>

#include "engine/camera/pinhole.h"
#include "engine/cloud/point_cloud.h"
#include "engine/geometry/oriented_box.h"

namespace graspscope {

/// A camera as data. Saved to and loaded from JSON by io/formats/view_spec_json, so that a view
/// seen in the window renders identically headless. The camera frame is OpenCV's: x right, y down,
/// z forward; `up` only orients the image.
struct ViewSpec {
  Eigen::Vector3d eye{0, 0, 0};
  Eigen::Vector3d target{0, 0, 1};
  Eigen::Vector3d up{0, -1, 0};
  double fovYDeg = 45.0;                        ///< Used when there are no intrinsics.
  std::optional<PinholeIntrinsics> intrinsics;  ///< When set: exact pinhole projection.
  int width = 1280;
  int height = 720;
  double zNear = 0.01;
  double zFar = 100.0;
  friend bool operator==(const ViewSpec&, const ViewSpec&) = default;
};

/// Orbit placement around a cloud: angles are about cloud.frame.up, measured from its front.
struct OrbitParams {
  double azimuthDeg = 25.0;
  double elevationDeg = 35.0;
  double distanceScale = 1.0;  ///< 1 = the bounds just fit the field of view.
};

/// The sensor's own view: camera at the origin looking +z with the frame's intrinsics, so a
/// render overlays the colour image pixel for pixel.
ViewSpec sensorView(const PinholeIntrinsics& intrinsics);

/// A perspective view looking at `box` from the direction `orbit` gives around `frame`'s up
/// axis, at the distance where every corner of the box just fits the image (4 % margins),
/// times orbit.distanceScale.
ViewSpec orbitView(const OrientedBox& box, const CloudFrame& frame, const OrbitParams& orbit,
                   int width, int height);

/// The intrinsics a view projects with (its own, or derived from fovYDeg and the image size).
PinholeIntrinsics effectiveIntrinsics(const ViewSpec& view);

/// World → camera (OpenCV axes) rigid transform.
Eigen::Matrix4d worldToCamera(const ViewSpec& view);

/// OpenGL clip transform for camera-frame points (OpenCV axes): pixel centres land exactly on
/// the pixel a pinhole projection names, with image row 0 at the top of the picture.
Eigen::Matrix4d cameraToClip(const ViewSpec& view);

/// cameraToClip · worldToCamera, in float for the GPU.
Eigen::Matrix4f viewProjection(const ViewSpec& view);

/// Continuous pixel coordinates (u, v) of a world point; nullopt behind the camera.
std::optional<Eigen::Vector2d> projectToPixel(const ViewSpec& view, const Eigen::Vector3d& world);

/// The same view at another image size: pinhole intrinsics are scaled about pixel centres,
/// a field-of-view camera keeps its vertical field of view.
ViewSpec resizeView(const ViewSpec& view, int width, int height);

/// The same view in a width×height picture without distortion: pinhole intrinsics scaled by
/// one factor, the largest that still shows the whole original picture, and centred (the rest
/// is margin); a field-of-view camera keeps its vertical field of view (as resizeView).
ViewSpec fitView(const ViewSpec& view, int width, int height);

/// Near and far planes that enclose `box` seen from `view` (with margins).
void fitDepthRange(ViewSpec& view, const OrientedBox& box);

}  // namespace graspscope
