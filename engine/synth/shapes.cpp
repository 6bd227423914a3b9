// graspscope: engine/synth/shapes.cpp
#include "engine/synth/shapes.h"

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "engine/core/error.h"

namespace graspscope {
namespace {

constexpr float kPi = 3.14159265358979323846f;

void requireTessellation(const Tessellation& t, const char* what) {
  if (t.segments < 3 || t.rings < 2)
    throw Error(std::string(what) + ": tessellation needs segments >= 3 and rings >= 2");
}

void requirePositive(float value, const char* what, const char* name) {
  if (!(value > 0) || !std::isfinite(value))
    throw Error(std::string(what) + ": " + name + " must be positive and finite");
}

/// Closes a stack of rings (each `n` vertices, angle increasing counter-clockwise about the
/// stack direction, rings ordered along it) with one vertex below the first ring and one above
/// the last. A pole and a flat cap's centre are the same topology, so every closed solid of
/// revolution and every tube comes through here and shares one proof of watertightness.
Mesh closeRingStack(const Eigen::Vector3f& bottom, const std::vector<Eigen::Vector3f>& rings, int n,
                    const Eigen::Vector3f& top) {
  Mesh mesh;
  const int ringCount = static_cast<int>(rings.size()) / n;
  mesh.vertices.reserve(rings.size() + 2);
  mesh.vertices.push_back(bottom);
  mesh.vertices.insert(mesh.vertices.end(), rings.begin(), rings.end());
  mesh.vertices.push_back(top);
  const int topIndex = static_cast<int>(mesh.vertices.size()) - 1;
  const auto at = [n](int ring, int j) { return 1 + ring * n + (j % n); };
  mesh.triangles.reserve(static_cast<std::size_t>(2 * n * ringCount));
  for (int j = 0; j < n; ++j)
    mesh.triangles.emplace_back(0, at(0, j + 1), at(0, j));
  for (int i = 0; i + 1 < ringCount; ++i)
    for (int j = 0; j < n; ++j) {
      const int a = at(i, j), b = at(i, j + 1), c = at(i + 1, j + 1), d = at(i + 1, j);
      mesh.triangles.emplace_back(a, b, c);
      mesh.triangles.emplace_back(a, c, d);
    }
  for (int j = 0; j < n; ++j)
    mesh.triangles.emplace_back(at(ringCount - 1, j), at(ringCount - 1, j + 1), topIndex);
  return mesh;
}

/// A rotation taking unit vector `from` onto unit vector `to`, well defined when they are
/// opposite (Eigen's FromTwoVectors picks an arbitrary axis there through an SVD).
Eigen::Matrix3f minimalRotation(const Eigen::Vector3f& from, const Eigen::Vector3f& to) {
  const Eigen::Vector3f axis = from.cross(to);
  const float s = axis.norm(), c = from.dot(to);
  if (s < 1e-7f) {
    if (c > 0) return Eigen::Matrix3f::Identity();
    Eigen::Vector3f perp = from.unitOrthogonal();
    return Eigen::AngleAxisf(kPi, perp).toRotationMatrix();
  }
  return Eigen::AngleAxisf(std::atan2(s, c), axis / s).toRotationMatrix();
}

}  // namespace

Mesh makeBox(const Eigen::Vector3f& size) {
  for (int k = 0; k < 3; ++k)
    requirePositive(size[k], "makeBox", "every side");
  Mesh mesh;
  const Eigen::Vector3f h = 0.5f * size;
  // Vertex i has bit 0 = +x, bit 1 = +y, bit 2 = +z.
  for (int i = 0; i < 8; ++i)
    mesh.vertices.emplace_back(i & 1 ? h.x() : -h.x(), i & 2 ? h.y() : -h.y(),
                               i & 4 ? h.z() : -h.z());
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    mesh.triangles.emplace_back(q[0], q[1], q[2]);
    mesh.triangles.emplace_back(q[0], q[2], q[3]);
  }
  return mesh;
}

Mesh makePrism(const std::vector<Eigen::Vector2f>& polygon, float length) {
  requirePositive(length, "makePrism", "length");
  const int n = static_cast<int>(polygon.size());
  if (n < 3) throw Error("makePrism: the polygon needs at least three points");
  for (const Eigen::Vector2f& p : polygon)
    if (!p.allFinite()) throw Error("makePrism: polygon points must be finite");
  // Fan triangles that all turn left and together sweep less than a turn about p0 cover the
  // polygon once, which is what makes the two caps and the side walls one closed surface.
  double sweep = 0;
  for (int i = 1; i + 1 < n; ++i) {
    const Eigen::Vector2d a = (polygon[i] - polygon[0]).cast<double>();
    const Eigen::Vector2d b = (polygon[i + 1] - polygon[0]).cast<double>();
    const double cross = a.x() * b.y() - a.y() * b.x();
    if (!(cross > 0))
      throw Error("makePrism: the polygon must be counter-clockwise and star-shaped about p0");
    sweep += std::atan2(cross, a.dot(b));
  }
  if (!(sweep < 2 * kPi)) throw Error("makePrism: the polygon winds more than once about p0");
  Mesh mesh;
  // Vertex i is polygon point i at the bottom (z = −length/2), n + i the same point on top.
  for (const float z : {-0.5f * length, 0.5f * length})
    for (const Eigen::Vector2f& p : polygon)
      mesh.vertices.emplace_back(p.x(), p.y(), z);
  for (int i = 1; i + 1 < n; ++i) {
    mesh.triangles.emplace_back(0, i + 1, i);
    mesh.triangles.emplace_back(n, n + i, n + i + 1);
  }
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    mesh.triangles.emplace_back(i, j, n + j);
    mesh.triangles.emplace_back(i, n + j, n + i);
  }
  return mesh;
}

Mesh makeLathe(const std::vector<Eigen::Vector2f>& profile, const Tessellation& t) {
  requireTessellation(t, "makeLathe");
  if (profile.size() < 2) throw Error("makeLathe: the profile needs at least two points");
  for (std::size_t i = 0; i < profile.size(); ++i) {
    const Eigen::Vector2f& p = profile[i];
    if (!p.allFinite() || p.x() < 0) throw Error("makeLathe: profile radii must be finite, >= 0");
    const bool end = i == 0 || i + 1 == profile.size();
    // An interior point on the axis would pinch the surface into two solids sharing a vertex.
    if (!end && p.x() == 0) throw Error("makeLathe: only the profile's end points may have r = 0");
    if (i > 0 && p == profile[i - 1])
      throw Error("makeLathe: consecutive profile points must differ");
  }
  const bool bottomPole = profile.front().x() == 0, topPole = profile.back().x() == 0;
  const std::size_t first = bottomPole ? 1 : 0;
  const std::size_t last = topPole ? profile.size() - 2 : profile.size() - 1;
  if (first > last) throw Error("makeLathe: the profile has no point off the axis");

  const int n = t.segments;
  std::vector<Eigen::Vector3f> rings;
  rings.reserve((last - first + 1) * static_cast<std::size_t>(n));
  for (std::size_t i = first; i <= last; ++i)
    for (int j = 0; j < n; ++j) {
      const float a = 2 * kPi * static_cast<float>(j) / static_cast<float>(n);
      rings.emplace_back(profile[i].x() * std::cos(a), profile[i].x() * std::sin(a),
                         profile[i].y());
    }
  return closeRingStack({0, 0, profile.front().y()}, rings, n, {0, 0, profile.back().y()});
}

Mesh makeCylinder(float radius, float height, const Tessellation& t) {
  requirePositive(radius, "makeCylinder", "radius");
  requirePositive(height, "makeCylinder", "height");
  return makeLathe({{radius, -0.5f * height}, {radius, 0.5f * height}}, t);
}

Mesh makeCone(float radius, float height, const Tessellation& t) {
  requirePositive(radius, "makeCone", "radius");
  requirePositive(height, "makeCone", "height");
  return makeLathe({{radius, -0.5f * height}, {0.f, 0.5f * height}}, t);
}

Mesh makeCapsule(float radius, float length, const Tessellation& t) {
  requirePositive(radius, "makeCapsule", "radius");
  if (!(length >= 0) || !std::isfinite(length))
    throw Error("makeCapsule: length must be finite and >= 0");
  requireTessellation(t, "makeCapsule");
  // Each hemisphere gets half the rings; the two equators are the cylinder's ends.
  const int quarter = std::max(1, t.rings / 2);
  std::vector<Eigen::Vector2f> profile;
  for (int k = 0; k <= quarter; ++k) {
    const float phi =
        -0.5f * kPi + 0.5f * kPi * static_cast<float>(k) / static_cast<float>(quarter);
    profile.emplace_back(k == 0 ? 0.f : radius * std::cos(phi),
                         -0.5f * length + radius * std::sin(phi));
  }
  for (int k = length > 0 ? 0 : 1; k <= quarter; ++k) {
    const float phi = 0.5f * kPi * static_cast<float>(k) / static_cast<float>(quarter);
    profile.emplace_back(k == quarter ? 0.f : radius * std::cos(phi),
                         0.5f * length + radius * std::sin(phi));
  }
  return makeLathe(profile, t);
}

Mesh makeSphere(float radius, const Tessellation& t) {
  requirePositive(radius, "makeSphere", "radius");
  requireTessellation(t, "makeSphere");
  return makeCapsule(radius, 0.f, Tessellation{t.segments, 2 * (t.rings / 2)});
}

Mesh makeEllipsoid(const Eigen::Vector3f& semiAxes, const Tessellation& t) {
  for (int k = 0; k < 3; ++k)
    requirePositive(semiAxes[k], "makeEllipsoid", "every semi-axis");
  // A positive scale keeps every triangle's orientation, so the sphere's proof carries over.
  Mesh mesh = makeSphere(1.f, t);
  for (Eigen::Vector3f& v : mesh.vertices)
    v = v.cwiseProduct(semiAxes);
  return mesh;
}

Mesh makeTorus(float majorRadius, float minorRadius, const Tessellation& t) {
  requirePositive(majorRadius, "makeTorus", "majorRadius");
  requirePositive(minorRadius, "makeTorus", "minorRadius");
  requireTessellation(t, "makeTorus");
  if (minorRadius >= majorRadius) throw Error("makeTorus: minorRadius must be < majorRadius");
  // `segments` around z, `rings` around the tube; both directions wrap, so no poles or seams.
  const int n = t.segments, m = std::max(3, t.rings);
  Mesh mesh;
  mesh.vertices.reserve(static_cast<std::size_t>(n * m));
  for (int i = 0; i < n; ++i) {
    const float u = 2 * kPi * static_cast<float>(i) / static_cast<float>(n);
    for (int j = 0; j < m; ++j) {
      const float v = 2 * kPi * static_cast<float>(j) / static_cast<float>(m);
      const float r = majorRadius + minorRadius * std::cos(v);
      mesh.vertices.emplace_back(r * std::cos(u), r * std::sin(u), minorRadius * std::sin(v));
    }
  }
  const auto at = [n, m](int i, int j) { return (i % n) * m + (j % m); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      const int a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      mesh.triangles.emplace_back(a, b, c);
      mesh.triangles.emplace_back(a, c, d);
    }
  return mesh;
}

Mesh makeTube(const std::vector<Eigen::Vector3f>& path, float radius, const Tessellation& t) {
  requirePositive(radius, "makeTube", "radius");
  requireTessellation(t, "makeTube");
  if (path.size() < 2) throw Error("makeTube: the path needs at least two points");
  std::vector<Eigen::Vector3f> dirs;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    if (!path[i].allFinite() || !path[i + 1].allFinite())
      throw Error("makeTube: path points must be finite");
    const Eigen::Vector3f d = path[i + 1] - path[i];
    if (!(d.norm() > 0)) throw Error("makeTube: consecutive path points must differ");
    dirs.push_back(d.normalized());
    if (i > 0 && dirs[i].dot(dirs[i - 1]) < -0.999f)
      throw Error("makeTube: the path must not turn back on itself");
  }
  const int n = t.segments, quarter = std::max(1, t.rings / 2);
  const auto ringAround = [&](const Eigen::Vector3f& c, const Eigen::Vector3f& u,
                              const Eigen::Vector3f& v, float r,
                              std::vector<Eigen::Vector3f>& out) {
    for (int j = 0; j < n; ++j) {
      const float a = 2 * kPi * static_cast<float>(j) / static_cast<float>(n);
      out.push_back(c + r * (std::cos(a) * u + std::sin(a) * v));
    }
  };
  std::vector<Eigen::Vector3f> rings;
  // (u, v, d) is right-handed so the shared stitching faces outward, as for the lathe.
  Eigen::Vector3f u = dirs.front().unitOrthogonal();
  Eigen::Vector3f d = dirs.front();
  // Start cap: latitudes from near the pole back to the equator of the first path point.
  for (int k = 1; k < quarter; ++k) {
    const float phi = 0.5f * kPi * static_cast<float>(quarter - k) / static_cast<float>(quarter);
    ringAround(path.front() - radius * std::sin(phi) * d, u, d.cross(u), radius * std::cos(phi),
               rings);
  }
  ringAround(path.front(), u, d.cross(u), radius, rings);
  for (std::size_t i = 1; i + 1 < path.size(); ++i) {
    // Mitre joint: the incoming cylinder's circle projected along d onto the bisector plane,
    // which is also where the outgoing cylinder's (transported) circle lands.
    const Eigen::Vector3f bisector = (dirs[i - 1] + dirs[i]).normalized();
    const float cosHalf = d.dot(bisector);
    for (int j = 0; j < n; ++j) {
      const float a = 2 * kPi * static_cast<float>(j) / static_cast<float>(n);
      const Eigen::Vector3f o = radius * (std::cos(a) * u + std::sin(a) * d.cross(u));
      rings.push_back(path[i] + o - d * (o.dot(bisector) / cosHalf));
    }
    // Parallel transport: the minimal rotation between segment directions never twists.
    const Eigen::Matrix3f r = minimalRotation(dirs[i - 1], dirs[i]);
    u = (r * u).normalized();
    d = dirs[i];
    u = (u - u.dot(d) * d).normalized();
  }
  ringAround(path.back(), u, d.cross(u), radius, rings);
  for (int k = 1; k < quarter; ++k) {
    const float phi = 0.5f * kPi * static_cast<float>(k) / static_cast<float>(quarter);
    ringAround(path.back() + radius * std::sin(phi) * d, u, d.cross(u), radius * std::cos(phi),
               rings);
  }
  return closeRingStack(path.front() - radius * dirs.front(), rings, n,
                        path.back() + radius * dirs.back());
}

}  // namespace graspscope
