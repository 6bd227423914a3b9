// graspscope: engine/geometry/ray_caster.cpp
#include "engine/geometry/ray_caster.h"

#include <embree3/rtcore.h>

#include <cmath>
#include <vector>

#include "engine/core/error.h"

namespace graspscope {

struct RayCaster::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::vector<Mesh> meshes;
  std::vector<std::vector<Eigen::Vector3f>>
      cornerNormals;  ///< 3 per triangle, or empty (face normals)
  bool committed = false;
  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

RayCaster::RayCaster() : impl_(std::make_unique<Impl>()) {
  impl_->device = rtcNewDevice("threads=1");  // callers parallelise over rays themselves
  if (!impl_->device) throw Error("Embree: cannot create a ray-casting device");
  impl_->scene = rtcNewScene(impl_->device);
  rtcSetSceneFlags(impl_->scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);
}

RayCaster::~RayCaster() = default;
RayCaster::RayCaster(RayCaster&&) noexcept = default;
RayCaster& RayCaster::operator=(RayCaster&&) noexcept = default;

namespace {

// Per triangle corner: the area-weighted mean of the normals of the faces around that vertex
// that meet this triangle's face at less than the crease angle.
std::vector<Eigen::Vector3f> smoothCornerNormals(const Mesh& mesh, float creaseAngleDeg) {
  std::vector<std::vector<int>> facesOfVertex(mesh.vertices.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k)
      facesOfVertex[static_cast<std::size_t>(mesh.triangles[t][k])].push_back(static_cast<int>(t));
  const float cosCrease = std::cos(creaseAngleDeg * 3.14159265f / 180.f);
  std::vector<Eigen::Vector3f> out(3 * mesh.triangles.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Eigen::Vector3f own = mesh.faceNormal(t);
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3f sum = Eigen::Vector3f::Zero();
      for (int f : facesOfVertex[static_cast<std::size_t>(mesh.triangles[t][k])]) {
        const Eigen::Vector3f n = mesh.faceNormal(static_cast<std::size_t>(f));
        if (n.dot(own) >= cosCrease) sum += mesh.faceArea(static_cast<std::size_t>(f)) * n;
      }
      out[3 * t + k] = sum.norm() > 0 ? Eigen::Vector3f(sum.normalized()) : own;
    }
  }
  return out;
}

}  // namespace

int RayCaster::addMesh(const Mesh& mesh, float creaseAngleDeg) {
  if (impl_->committed) throw Error("RayCaster: addMesh after commit");
  RTCGeometry g = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
      g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), mesh.vertices.size()));
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    for (int c = 0; c < 3; ++c)
      v[3 * i + c] = mesh.vertices[i][c];
  auto* ix = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
      g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), mesh.triangles.size()));
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
    for (int c = 0; c < 3; ++c)
      ix[3 * i + c] = static_cast<unsigned>(mesh.triangles[i][c]);
  rtcCommitGeometry(g);
  const unsigned id = rtcAttachGeometry(impl_->scene, g);
  rtcReleaseGeometry(g);
  if (id != impl_->meshes.size()) throw Error("RayCaster: unexpected Embree geometry id");
  impl_->meshes.push_back(mesh);
  impl_->cornerNormals.push_back(creaseAngleDeg > 0 ? smoothCornerNormals(mesh, creaseAngleDeg)
                                                    : std::vector<Eigen::Vector3f>{});
  return static_cast<int>(id);
}

void RayCaster::commit() {
  rtcCommitScene(impl_->scene);
  impl_->committed = true;
}

const Mesh& RayCaster::mesh(int index) const {
  return impl_->meshes.at(static_cast<std::size_t>(index));
}

RayHit RayCaster::cast(const Eigen::Vector3f& o, const Eigen::Vector3f& d, float tNear,
                       float tFar) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh;
  rh.ray.org_x = o.x();
  rh.ray.org_y = o.y();
  rh.ray.org_z = o.z();
  rh.ray.dir_x = d.x();
  rh.ray.dir_y = d.y();
  rh.ray.dir_z = d.z();
  rh.ray.tnear = tNear;
  rh.ray.tfar = tFar;
  rh.ray.time = 0.f;
  rh.ray.mask =
      0xFFFFFFFFu;  // Debian's Embree is built with ray masks: a zero mask culls every ray
  rh.ray.id = 0;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &context, &rh);
  RayHit h;
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return h;
  h.hit = true;
  h.t = rh.ray.tfar;
  h.mesh = static_cast<int>(rh.hit.geomID);
  h.triangle = static_cast<int>(rh.hit.primID);
  h.point = o + h.t * d;
  h.faceNormal = impl_->meshes[rh.hit.geomID].faceNormal(rh.hit.primID);
  h.normal = h.faceNormal;
  const auto& corners = impl_->cornerNormals[rh.hit.geomID];
  if (!corners.empty()) {
    // Embree's barycentrics: the hit is (1 − u − v)·v0 + u·v1 + v·v2.
    const float u = rh.hit.u, v = rh.hit.v;
    const Eigen::Vector3f n = (1 - u - v) * corners[3 * rh.hit.primID] +
                              u * corners[3 * rh.hit.primID + 1] +
                              v * corners[3 * rh.hit.primID + 2];
    if (n.norm() > 0) h.normal = n.normalized();
  }
  return h;
}

bool RayCaster::inside(const Eigen::Vector3f& p) const {
  // A slightly irrational direction avoids rays that run exactly along edges of axis-aligned
  // meshes.
  const Eigen::Vector3f dir = Eigen::Vector3f(0.5773f, 0.5774f, 0.5775f).normalized();
  const RayHit h = cast(p, dir);
  return h.hit && !h.entering(dir);
}

}  // namespace graspscope
