// graspscope: engine/synth/shapes.h — watertight meshes of GraspNet-sized primitives.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "engine/geometry/mesh.h"

namespace graspscope {

/// Tessellation density of the curved primitives: segments around, rings along.
struct Tessellation {
  int segments = 48;
  int rings = 24;
};

/// Every builder returns a closed, consistently oriented mesh (isWatertight) centred on its
/// bounding box centre unless noted, with outward normals, in metres.
Mesh makeBox(const Eigen::Vector3f& size);
/// Axis along z.
Mesh makeCylinder(float radius, float height, const Tessellation& t = {});
Mesh makeSphere(float radius, const Tessellation& t = {});
/// Axis along z; `length` is the length of the cylindrical part (total = length + 2·radius).
Mesh makeCapsule(float radius, float length, const Tessellation& t = {});
/// Axis along z, base at z = −height/2, apex at +height/2.
Mesh makeCone(float radius, float height, const Tessellation& t = {});
/// In the xy plane around z.
Mesh makeTorus(float majorRadius, float minorRadius, const Tessellation& t = {});
/// Surface of revolution about z of a profile of (r, z) points from bottom to top; ends with
/// r > 0 are closed by flat caps. Not re-centred.
Mesh makeLathe(const std::vector<Eigen::Vector2f>& profile, const Tessellation& t = {});
/// The polygon (x, y), counter-clockwise, extruded along z over [−length/2, length/2]. The
/// caps are fans from the first point, so the polygon must be star-shaped about it: every
/// triangle (p0, pi, pi+1) counter-clockwise, sweeping less than a full turn (convex polygons
/// and an L from its outer corner qualify). Not re-centred in x and y.
Mesh makePrism(const std::vector<Eigen::Vector2f>& polygon, float length);
/// A sphere scaled to semi-axes (a, b, c) along x, y, z.
Mesh makeEllipsoid(const Eigen::Vector3f& semiAxes, const Tessellation& t = {});
/// A tube of `radius` swept along a polyline with hemispherical end caps. Not re-centred.
Mesh makeTube(const std::vector<Eigen::Vector3f>& path, float radius, const Tessellation& t = {});

}  // namespace graspscope
