// graspscope: engine/geometry/ray_caster.h — ray casting against triangle meshes (Embree 3
// inside the .cpp; Open3D's RaycastingScene is broken in Debian's build, toolchain.md §2).
#pragma once

#include <Eigen/Core>
#include <limits>
#include <memory>

#include "engine/geometry/mesh.h"

namespace graspscope {

/// The first surface a ray meets.
struct RayHit {
  bool hit = false;
  float t = std::numeric_limits<float>::infinity();  ///< distance along the (unit) direction
  int mesh = -1;                                     ///< index returned by addMesh
  int triangle = -1;
  Eigen::Vector3f point = Eigen::Vector3f::Zero();
  /// Unit outward surface normal: the face normal, or for meshes added with a crease angle the
  /// corner normals interpolated across smooth edges (a tessellated sphere reads as a sphere).
  Eigen::Vector3f normal = Eigen::Vector3f::Zero();
  Eigen::Vector3f faceNormal =
      Eigen::Vector3f::Zero();  ///< unit outward normal of the hit triangle
  /// True when the ray enters the solid here (it travels against the outward face normal).
  bool entering(const Eigen::Vector3f& direction) const { return faceNormal.dot(direction) < 0; }
};

/// A static set of meshes to cast rays at. Add meshes, commit once, then cast from any number
/// of threads.
class RayCaster {
 public:
  RayCaster();
  ~RayCaster();
  RayCaster(RayCaster&&) noexcept;
  RayCaster& operator=(RayCaster&&) noexcept;
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;

  /// Adds a copy of `mesh`; returns its index for RayHit::mesh. With creaseAngleDeg > 0, hit
  /// normals are smoothed across edges whose faces meet at less than that angle.
  int addMesh(const Mesh& mesh, float creaseAngleDeg = 0.f);

  /// Builds the acceleration structure; call once after the last addMesh.
  void commit();
  /// First hit of the ray origin + t·direction with tNear < t < tFar; `direction` must be unit.
  RayHit cast(const Eigen::Vector3f& origin, const Eigen::Vector3f& direction, float tNear = 0.f,
              float tFar = std::numeric_limits<float>::infinity()) const;
  /// Whether a point lies inside the closed meshes: the first hit of a ray is an exit.
  bool inside(const Eigen::Vector3f& point) const;
  const Mesh& mesh(int index) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace graspscope
