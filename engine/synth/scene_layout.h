// graspscope: engine/synth/scene_layout.h — objects resting on a table, and the cameras.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "engine/core/random.h"
#include "engine/synth/object_library.h"

namespace graspscope {

/// One object of a scene: a library model and its pose in the table frame (z up, table top
/// at z = 0).
struct PlacedObject {
  int modelId = 0;
  Eigen::Matrix4d objectToTable = Eigen::Matrix4d::Identity();
};

/// How objects are spread on the table.
struct LayoutOptions {
  int minObjects = 5;
  int maxObjects = 10;
  Eigen::Vector2d areaHalfExtent{0.22, 0.18};  ///< objects' centres stay within ±this (m)
  double gap = 0.003;                          ///< minimum clearance between footprints (m)
  int attemptsPerObject = 400;
};

/// Picks distinct models and places each on one of its stable rest rotations with a random
/// yaw, lowest point on the table. Footprints (2-D convex hulls) never overlap, so objects
/// never interpenetrate; they may stand close (clutter). Throws graspscope::Error when the
/// table cannot hold the minimum number of objects.
std::vector<PlacedObject> layoutScene(const std::vector<ObjectModel>& library,
                                      const LayoutOptions& options, SplitMix64& rng);

/// The 2-D convex hull (counter-clockwise) of points' x, y.
std::vector<Eigen::Vector2d> convexHull2d(std::vector<Eigen::Vector2d> points);
/// Whether two convex polygons, grown by `gap`, overlap (separating-axis test).
bool convexPolygonsOverlap(const std::vector<Eigen::Vector2d>& a,
                           const std::vector<Eigen::Vector2d>& b, double gap);

/// Where the cameras stand: GraspNet films each scene from a sweep over a viewing hemisphere.
struct TrajectoryOptions {
  double azimuthStartDeg = -80, azimuthEndDeg = 80;
  double elevationMinDeg = 40, elevationMaxDeg = 75;
  double distanceMin = 0.45, distanceMax = 0.62;

  Eigen::Vector3d target{0, 0, 0.03};
};

/// Camera → table transforms (OpenCV camera axes: x right, y down, z forward) of `frames`
/// views along the sweep, looking at the target with the table's up pointing up in the image.
/// `phase` offsets the sweep (the second camera films from slightly different places).
std::vector<Eigen::Matrix4d> hemisphereTrajectory(int frames, const TrajectoryOptions& options,
                                                  double phase = 0);

}  // namespace graspscope
