// graspscope: engine/synth/scene_layout.cpp
#include "engine/synth/scene_layout.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "engine/core/error.h"

namespace graspscope {

std::vector<Eigen::Vector2d> convexHull2d(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const auto& a, const auto& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (p.size() < 3) return p;
  const auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a,
                        const Eigen::Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  std::vector<Eigen::Vector2d> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {  // monotone chain, lower hull
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0)
      --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {  // upper hull
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0)
      --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

bool convexPolygonsOverlap(const std::vector<Eigen::Vector2d>& a,
                           const std::vector<Eigen::Vector2d>& b, double gap) {
  for (const auto* poly : {&a, &b}) {
    for (std::size_t i = 0; i < poly->size(); ++i) {
      const Eigen::Vector2d e = (*poly)[(i + 1) % poly->size()] - (*poly)[i];
      Eigen::Vector2d axis(-e.y(), e.x());
      if (axis.norm() < 1e-12) continue;
      axis.normalize();
      double minA = 1e30, maxA = -1e30, minB = 1e30, maxB = -1e30;
      for (const auto& q : a)
        minA = std::min(minA, axis.dot(q)), maxA = std::max(maxA, axis.dot(q));
      for (const auto& q : b)
        minB = std::min(minB, axis.dot(q)), maxB = std::max(maxB, axis.dot(q));
      if (maxA + gap <= minB || maxB + gap <= minA) return false;  // separated along this axis
    }
  }
  return true;
}

std::vector<PlacedObject> layoutScene(const std::vector<ObjectModel>& library,
                                      const LayoutOptions& o, SplitMix64& rng) {
  if (library.empty()) throw Error("the object library is empty");
  const int maxK = std::min<int>(o.maxObjects, static_cast<int>(library.size()));
  const int minK = std::min(o.minObjects, maxK);
  const int want = minK + static_cast<int>(rng.below(static_cast<std::uint64_t>(maxK - minK + 1)));
  // A random order of the library; objects that do not fit are skipped for the next one.
  std::vector<int> order(library.size());
  std::iota(order.begin(), order.end(), 0);
  for (std::size_t i = order.size(); i > 1; --i)
    std::swap(order[i - 1], order[rng.below(i)]);

  std::vector<PlacedObject> placed;
  std::vector<std::vector<Eigen::Vector2d>> footprints;
  for (int index : order) {
    if (static_cast<int>(placed.size()) >= want) break;
    const ObjectModel& model = library[static_cast<std::size_t>(index)];
    for (int attempt = 0; attempt < o.attemptsPerObject; ++attempt) {
      const Eigen::Matrix3d rest =
          model.restRotations[rng.below(model.restRotations.size())].cast<double>();
      const Eigen::Matrix3d yaw =
          Eigen::AngleAxisd(2 * M_PI * rng.uniform(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
      const Eigen::Matrix3d r = yaw * rest;
      double minZ = 1e30;
      std::vector<Eigen::Vector2d> xy;
      for (const auto& v : model.mesh.vertices) {
        const Eigen::Vector3d p = r * v.cast<double>();
        minZ = std::min(minZ, p.z());
        xy.emplace_back(p.x(), p.y());
      }
      const Eigen::Vector2d c((2 * rng.uniform() - 1) * o.areaHalfExtent.x(),
                              (2 * rng.uniform() - 1) * o.areaHalfExtent.y());
      std::vector<Eigen::Vector2d> hull = convexHull2d(xy);
      for (auto& q : hull)
        q += c;
      bool clear = true;
      for (const auto& f : footprints)
        clear = clear && !convexPolygonsOverlap(hull, f, o.gap);
      if (!clear) continue;
      PlacedObject p;
      p.modelId = model.id;
      p.objectToTable.topLeftCorner<3, 3>() = r;
      p.objectToTable.topRightCorner<3, 1>() = Eigen::Vector3d(c.x(), c.y(), -minZ);
      placed.push_back(p);
      footprints.push_back(hull);
      break;
    }
  }
  if (static_cast<int>(placed.size()) < minK)
    throw Error("could place only " + std::to_string(placed.size()) + " of at least " +
                std::to_string(minK) + " objects on the table; use fewer objects or smaller ones");
  return placed;
}

std::vector<Eigen::Matrix4d> hemisphereTrajectory(int frames, const TrajectoryOptions& o,
                                                  double phase) {
  std::vector<Eigen::Matrix4d> poses;
  for (int i = 0; i < frames; ++i) {
    const double s = frames > 1 ? static_cast<double>(i) / (frames - 1) : 0.5;
    const double az =
        (o.azimuthStartDeg + (o.azimuthEndDeg - o.azimuthStartDeg) * s) * M_PI / 180 + phase;
    // Elevation and distance breathe along the sweep, like an arm moving over a quarter sphere.
    const double wave = 0.5 - 0.5 * std::cos(2 * M_PI * s * 1.5 + phase);
    const double el =
        (o.elevationMinDeg + (o.elevationMaxDeg - o.elevationMinDeg) * wave) * M_PI / 180;
    const double dist = o.distanceMin + (o.distanceMax - o.distanceMin) * (1 - wave);
    // Camera in front of the table (−y side), looking at the target.
    const Eigen::Vector3d eye =
        o.target + dist * Eigen::Vector3d(std::cos(el) * std::sin(az), -std::cos(el) * std::cos(az),
                                          std::sin(el));
    const Eigen::Vector3d z = (o.target - eye).normalized();
    Eigen::Vector3d x =
        z.cross(Eigen::Vector3d::UnitZ());  // image right; table up maps to image up
    if (x.norm() < 1e-9) x = Eigen::Vector3d::UnitX();
    x.normalize();
    const Eigen::Vector3d y = z.cross(x);
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.block<3, 1>(0, 0) = x;
    m.block<3, 1>(0, 1) = y;
    m.block<3, 1>(0, 2) = z;
    m.block<3, 1>(0, 3) = eye;
    poses.push_back(m);
  }
  return poses;
}

}  // namespace graspscope
