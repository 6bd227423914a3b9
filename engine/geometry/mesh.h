// graspscope: engine/geometry/mesh.h
#pragma once

#include <Eigen/Core>
#include <vector>

#include "engine/cloud/point_cloud.h"

namespace graspscope {

/// A triangle mesh as plain data. Triangles are counter-clockwise seen from outside, so
/// (v1 − v0) × (v2 − v0) points out of the solid. Object meshes of graspscope are closed
/// (watertight) in metres, in the object's own frame.
struct Mesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3i> triangles;

  std::size_t size() const { return triangles.size(); }
  /// Unit outward normal of triangle t (zero for a degenerate triangle).
  Eigen::Vector3f faceNormal(std::size_t t) const;
  /// Area of triangle t.
  float faceArea(std::size_t t) const;
  Aabb bounds() const;
  double surfaceArea() const;
  /// Enclosed volume by the divergence theorem (positive for outward-facing closed meshes).
  double volume() const;
  /// Centre of mass of the enclosed solid (uniform density); needs a closed mesh.
  Eigen::Vector3d centroid() const;
  /// Appends another mesh (its triangles re-indexed).
  void append(const Mesh& other);
  /// Applies x ↦ R·x + t to every vertex.
  void transform(const Eigen::Matrix3f& rotation, const Eigen::Vector3f& translation);
};

/// True when every edge is shared by exactly two triangles that traverse it in opposite
/// directions (closed, consistently oriented, no boundary).
bool isWatertight(const Mesh& mesh);

}  // namespace graspscope
