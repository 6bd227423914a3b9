// graspscope: engine/cloud/point_cloud.cpp
#include "engine/cloud/point_cloud.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/core/error.h"

namespace graspscope {

const ScalarField* PointCloud::field(std::string_view name) const {
  for (const auto& f : fields_)
    if (f.name == name) return &f;
  return nullptr;
}

void PointCloud::setField(ScalarField field) {
  if (field.values.size() != size()) {
    throw Error("field '" + field.name + "' has " + std::to_string(field.values.size()) +
                " values but the cloud has " + std::to_string(size()) + " points");
  }
  for (auto& f : fields_) {
    if (f.name == field.name) {
      f = std::move(field);
      return;
    }
  }
  fields_.push_back(std::move(field));
}

std::vector<std::string> PointCloud::fieldNames() const {
  std::vector<std::string> names;
  for (const auto& f : fields_)
    names.push_back(f.name);
  return names;
}

Aabb PointCloud::bounds() const {
  Aabb box;
  if (positions.empty()) return box;
  box.min = box.max = positions.front();
  for (const auto& p : positions) {
    box.min = box.min.cwiseMin(p);
    box.max = box.max.cwiseMax(p);
  }
  return box;
}

Aabb PointCloud::robustBounds(float lo, float hi) const {
  Aabb box;
  if (positions.empty()) return box;
  std::vector<float> axis(positions.size());
  for (int a = 0; a < 3; ++a) {
    for (std::size_t i = 0; i < positions.size(); ++i)
      axis[i] = positions[i][a];
    const auto at = [&](float q) {
      const auto k = static_cast<std::size_t>(q * static_cast<float>(axis.size() - 1));
      std::nth_element(axis.begin(), axis.begin() + static_cast<std::ptrdiff_t>(k), axis.end());
      return axis[k];
    };
    box.min[a] = at(lo);
    box.max[a] = at(hi);
  }
  return box;
}

OrientedBox PointCloud::frameAlignedBounds(float lo, float hi) const {
  OrientedBox box;
  if (positions.empty()) return box;
  const Eigen::Vector3f up = frame.up.normalized();
  const Eigen::Vector3f front = (frame.front - frame.front.dot(up) * up).normalized();
  box.axes.col(0) = up.cross(front);
  box.axes.col(1) = front;
  box.axes.col(2) = up;
  PointCloud local;
  local.positions.reserve(positions.size());
  for (const auto& p : positions)
    local.positions.push_back(box.axes.transpose() * p);
  const Aabb b = local.robustBounds(lo, hi);
  box.center = box.axes * b.center();
  box.halfExtent = 0.5f * b.extent();
  return box;
}

PointCloud PointCloud::select(const std::vector<bool>& keep) const {
  PointCloud out;
  out.frame = frame;
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < keep.size() && i < size(); ++i)
    if (keep[i]) idx.push_back(i);
  out.positions.reserve(idx.size());
  for (auto i : idx)
    out.positions.push_back(positions[i]);
  if (hasColors())
    for (auto i : idx)
      out.colors.push_back(colors[i]);
  for (const auto& f : fields_) {
    ScalarField g{f.name, {}, f.categorical};
    g.values.reserve(idx.size());
    for (auto i : idx)
      g.values.push_back(f.values[i]);
    out.fields_.push_back(std::move(g));
  }
  return out;
}

std::optional<std::size_t> firstNonFinitePoint(const PointCloud& cloud) {
  for (std::size_t i = 0; i < cloud.positions.size(); ++i)
    if (!cloud.positions[i].allFinite()) return i;
  return std::nullopt;
}

void requireFinite(const PointCloud& cloud, const std::string& source) {
  if (auto bad = firstNonFinitePoint(cloud)) {
    std::size_t count = 0;
    for (const auto& p : cloud.positions)
      count += p.allFinite() ? 0 : 1;
    throw Error(source, std::to_string(count) + " of " + std::to_string(cloud.size()) +
                            " points have NaN or infinite coordinates (first at index " +
                            std::to_string(*bad) + "); pass --drop-nan to remove them");
  }
}

std::size_t dropNonFinite(PointCloud& cloud) {
  std::vector<bool> keep(cloud.size());
  std::size_t removed = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    keep[i] = cloud.positions[i].allFinite();
    removed += keep[i] ? 0 : 1;
  }
  if (removed) cloud = cloud.select(keep);
  return removed;
}

void addHeightField(PointCloud& cloud) {
  ScalarField h{"height", std::vector<float>(cloud.size()), false};
  if (cloud.frame.support) {
    for (std::size_t i = 0; i < cloud.size(); ++i)
      h.values[i] = cloud.frame.support->signedDistance(cloud.positions[i]);
    cloud.setField(std::move(h));
    return;
  }
  const Eigen::Vector3f up = cloud.frame.up.normalized();
  float lowest = std::numeric_limits<float>::infinity();
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    h.values[i] = up.dot(cloud.positions[i]);
    lowest = std::min(lowest, h.values[i]);
  }
  for (auto& v : h.values)
    v -= lowest;
  cloud.setField(std::move(h));
}

}  // namespace graspscope

namespace graspscope {

bool alignFrameToSupportPlane(PointCloud& cloud) {
  auto plane = fitDominantPlane(cloud.positions);
  if (!plane) return false;
  // The sensor (origin) looks at the table's top side: make the normal point toward it.
  if (plane->offset < 0) {
    plane->normal = -plane->normal;
    plane->offset = -plane->offset;
  }
  const Eigen::Vector3f up = plane->normal;
  Eigen::Vector3f front = Eigen::Vector3f(0.f, 0.f, -1.f);
  front -= front.dot(up) * up;
  if (front.norm() < 1e-3f) {  // looking straight down: put the image's bottom edge in front
    front = Eigen::Vector3f(0.f, 1.f, 0.f) - up.y() * up;
  }
  cloud.frame.up = up;
  cloud.frame.front = front.normalized();
  cloud.frame.support = plane;
  return true;
}

}  // namespace graspscope
