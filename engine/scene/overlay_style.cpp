// graspscope: engine/scene/overlay_style.cpp
#include "engine/scene/overlay_style.h"

#include <Eigen/Geometry>
#include <cmath>

namespace graspscope {

Mesh makeArrowMesh(const Eigen::Vector3f& tail, const Eigen::Vector3f& tip, float radius,
                   int segments) {
  Mesh m;
  const Eigen::Vector3f axis = tip - tail;
  const float length = axis.norm();
  if (length <= 0 || segments < 3) return m;
  const Eigen::Vector3f dir = axis / length, u = dir.unitOrthogonal(), w = dir.cross(u);
  const float headLength = std::min(0.35f * length, 6.f * radius), headRadius = 2.5f * radius;
  const Eigen::Vector3f neck = tip - headLength * dir;
  // Rings: shaft at the tail, shaft at the neck, head at the neck; then the tip and tail centres.
  const float rings[3] = {radius, radius, headRadius};
  const Eigen::Vector3f centres[3] = {tail, neck, neck};
  for (int r = 0; r < 3; ++r)
    for (int s = 0; s < segments; ++s) {
      const float a =
          2.f * static_cast<float>(M_PI) * static_cast<float>(s) / static_cast<float>(segments);
      m.vertices.push_back(centres[r] + rings[r] * (std::cos(a) * u + std::sin(a) * w));
    }
  const int tipIndex = static_cast<int>(m.vertices.size());
  m.vertices.push_back(tip);
  const int tailIndex = static_cast<int>(m.vertices.size());
  m.vertices.push_back(tail);
  for (int s = 0; s < segments; ++s) {
    const int a = s, b = (s + 1) % segments;
    m.triangles.emplace_back(a, b, segments + b);  // shaft
    m.triangles.emplace_back(a, segments + b, segments + a);
    m.triangles.emplace_back(segments + a, segments + b,
                             2 * segments + b);  // neck ring to head ring
    m.triangles.emplace_back(segments + a, 2 * segments + b, 2 * segments + a);
    m.triangles.emplace_back(2 * segments + a, 2 * segments + b, tipIndex);  // head cone
    m.triangles.emplace_back(tailIndex, b, a);                               // tail cap
  }
  return m;
}

Mesh makeConeMesh(const Eigen::Vector3f& apex, const Eigen::Vector3f& axis, float halfAngle,
                  float height, int segments) {
  Mesh m;
  if (!(axis.norm() > 0) || !(height > 0) || segments < 3) return m;
  const Eigen::Vector3f dir = axis.normalized(), u = dir.unitOrthogonal(), w = dir.cross(u);
  const float radius = height * std::tan(halfAngle);
  const Eigen::Vector3f base = apex + height * dir;
  for (int s = 0; s < segments; ++s) {
    const float a =
        2.f * static_cast<float>(M_PI) * static_cast<float>(s) / static_cast<float>(segments);
    m.vertices.push_back(base + radius * (std::cos(a) * u + std::sin(a) * w));
  }
  const int apexIndex = segments, baseIndex = segments + 1;
  m.vertices.push_back(apex);
  m.vertices.push_back(base);
  for (int s = 0; s < segments; ++s) {
    const int a = s, b = (s + 1) % segments;
    m.triangles.emplace_back(apexIndex, b, a);
    m.triangles.emplace_back(baseIndex, a, b);
  }
  return m;
}

Mesh makeSphereMesh(const Eigen::Vector3f& center, float radius, int rings, int segments) {
  Mesh m;
  if (!(radius > 0) || rings < 2 || segments < 3) return m;
  // Latitude rings between the poles, then the two poles.
  for (int r = 1; r < rings; ++r) {
    const float theta =
        static_cast<float>(M_PI) * static_cast<float>(r) / static_cast<float>(rings);
    for (int s = 0; s < segments; ++s) {
      const float phi =
          2.f * static_cast<float>(M_PI) * static_cast<float>(s) / static_cast<float>(segments);
      m.vertices.push_back(center + radius * Eigen::Vector3f(std::sin(theta) * std::cos(phi),
                                                             std::sin(theta) * std::sin(phi),
                                                             std::cos(theta)));
    }
  }
  const int top = static_cast<int>(m.vertices.size()), bottom = top + 1;
  m.vertices.push_back(center + Eigen::Vector3f(0, 0, radius));
  m.vertices.push_back(center - Eigen::Vector3f(0, 0, radius));
  const auto at = [&](int r, int s) { return r * segments + (s % segments); };
  for (int s = 0; s < segments; ++s) {
    m.triangles.emplace_back(top, at(0, s), at(0, s + 1));
    m.triangles.emplace_back(bottom, at(rings - 2, s + 1), at(rings - 2, s));
    for (int r = 0; r + 1 < rings - 1; ++r) {
      m.triangles.emplace_back(at(r, s), at(r + 1, s), at(r + 1, s + 1));
      m.triangles.emplace_back(at(r, s), at(r + 1, s + 1), at(r, s + 1));
    }
  }
  return m;
}

}  // namespace graspscope
