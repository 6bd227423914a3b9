// graspscope: engine/geometry/mesh.cpp
#include "engine/geometry/mesh.h"

#include <Eigen/Geometry>
#include <cstdint>
#include <unordered_map>

namespace graspscope {

Eigen::Vector3f Mesh::faceNormal(std::size_t t) const {
  const auto& f = triangles[t];
  const Eigen::Vector3f n =
      (vertices[f[1]] - vertices[f[0]]).cross(vertices[f[2]] - vertices[f[0]]);
  const float len = n.norm();
  return len > 0 ? Eigen::Vector3f(n / len) : Eigen::Vector3f::Zero();
}

float Mesh::faceArea(std::size_t t) const {
  const auto& f = triangles[t];
  return 0.5f * (vertices[f[1]] - vertices[f[0]]).cross(vertices[f[2]] - vertices[f[0]]).norm();
}

Aabb Mesh::bounds() const {
  Aabb b;
  if (vertices.empty()) return b;
  b.min = b.max = vertices.front();
  for (const auto& v : vertices) {
    b.min = b.min.cwiseMin(v);
    b.max = b.max.cwiseMax(v);
  }
  return b;
}

double Mesh::surfaceArea() const {
  double a = 0;
  for (std::size_t t = 0; t < triangles.size(); ++t)
    a += faceArea(t);
  return a;
}

double Mesh::volume() const {
  double v = 0;
  for (const auto& f : triangles)
    v += vertices[f[0]].cast<double>().dot(
        vertices[f[1]].cast<double>().cross(vertices[f[2]].cast<double>()));
  return v / 6.0;
}

Eigen::Vector3d Mesh::centroid() const {
  double v = 0;
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& f : triangles) {
    const Eigen::Vector3d a = vertices[f[0]].cast<double>(), b = vertices[f[1]].cast<double>(),
                          d = vertices[f[2]].cast<double>();
    const double tv = a.dot(b.cross(d)) / 6.0;  // signed volume of the tetrahedron (0, a, b, d)
    v += tv;
    c += tv * (a + b + d) / 4.0;
  }
  return v != 0 ? Eigen::Vector3d(c / v) : Eigen::Vector3d::Zero();
}

void Mesh::append(const Mesh& other) {
  const int base = static_cast<int>(vertices.size());
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  for (const auto& t : other.triangles)
    triangles.push_back(t + Eigen::Vector3i::Constant(base));
}

void Mesh::transform(const Eigen::Matrix3f& r, const Eigen::Vector3f& t) {
  for (auto& v : vertices)
    v = r * v + t;
}

bool isWatertight(const Mesh& mesh) {
  // Directed edge (a → b) counts; a closed, consistently oriented mesh has each directed edge
  // exactly once and its reverse exactly once.
  std::unordered_map<std::uint64_t, int> directed;
  const auto key = [](int a, int b) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
           static_cast<std::uint32_t>(b);
  };
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      if (a == b) return false;
      if (++directed[key(a, b)] > 1) return false;
    }
  for (const auto& [k, count] : directed) {
    const int a = static_cast<int>(k >> 32), b = static_cast<int>(k & 0xffffffffu);
    if (!directed.count(key(b, a))) return false;
  }
  return !mesh.triangles.empty();
}

}  // namespace graspscope
