// graspscope: engine/gsnet/cylinder_query.cpp
#include "engine/gsnet/cylinder_query.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <unordered_map>

#include "engine/core/error.h"

namespace graspscope::gsnet {
namespace {

void checkSizes(std::size_t centres, std::size_t rotations, const CylinderParams& params) {
  if (centres != rotations)
    throw Error("GSNet cylinder query: " + std::to_string(centres) + " centres but " +
                std::to_string(rotations) + " rotations");
  if (params.nsample < 1)
    throw Error("GSNet cylinder query: nsample must be at least 1, not " +
                std::to_string(params.nsample));
}

// Cell key of a grid coordinate; 21 bits per axis covers ±1e6 cells (tens of km at 6.5 cm).
std::uint64_t cellKey(std::int64_t x, std::int64_t y, std::int64_t z) {
  constexpr std::int64_t kOffset = 1 << 20;
  const auto part = [](std::int64_t v) {
    return static_cast<std::uint64_t>(std::clamp<std::int64_t>(v + kOffset, 0, (1 << 21) - 1));
  };
  return part(x) << 42 | part(y) << 21 | part(z);
}

}  // namespace

bool insideCylinder(const Eigen::Vector3f& p, const Eigen::Vector3f& c, const Eigen::Matrix3f& r,
                    const CylinderParams& params) {
  // The kernel reads rot row-major as r0..r8 and forms x_rot = r0·x + r3·y + r6·z etc., which
  // is Rᵀ(p − c); same operand order here.
  const float x = p.x() - c.x(), y = p.y() - c.y(), z = p.z() - c.z();
  const float xRot = r(0, 0) * x + r(1, 0) * y + r(2, 0) * z;
  const float yRot = r(0, 1) * x + r(1, 1) * y + r(2, 1) * z;
  const float zRot = r(0, 2) * x + r(1, 2) * y + r(2, 2) * z;
  const float d2 = yRot * yRot + zRot * zRot;
  const float radius2 = params.radius * params.radius;
  return d2 < radius2 && xRot > params.hmin && xRot < params.hmax;
}

std::vector<int> cylinderQuery(std::span<const Eigen::Vector3f> points,
                               std::span<const Eigen::Vector3f> centres,
                               std::span<const Eigen::Matrix3f> rotations,
                               const CylinderParams& params) {
  checkSizes(centres.size(), rotations.size(), params);
  const std::size_t k = static_cast<std::size_t>(params.nsample);
  std::vector<int> out(centres.size() * k, 0);  // the kernel's zero-initialised buffer

  // Every inside point is within the cylinder's bounding sphere of the centre; cells at least
  // that wide mean the 27 cells around the centre's cell hold all of them. The 1 % margin
  // covers float rounding in the exact test.
  const float h = std::max(std::abs(params.hmin), std::abs(params.hmax));
  const float reach = std::sqrt(params.radius * params.radius + h * h);
  const double cell = std::max(1e-6, 1.01 * static_cast<double>(reach));
  const auto cellOf = [cell](float v) {
    return static_cast<std::int64_t>(std::floor(static_cast<double>(v) / cell));
  };
  std::unordered_map<std::uint64_t, std::vector<int>> grid;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3f& p = points[i];
    if (!p.allFinite()) continue;  // never inside: every comparison with NaN fails
    grid[cellKey(cellOf(p.x()), cellOf(p.y()), cellOf(p.z()))].push_back(static_cast<int>(i));
  }

  std::vector<int> candidates;
  for (std::size_t j = 0; j < centres.size(); ++j) {
    const Eigen::Vector3f& c = centres[j];
    if (!c.allFinite()) continue;
    candidates.clear();
    const std::int64_t cx = cellOf(c.x()), cy = cellOf(c.y()), cz = cellOf(c.z());
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          const auto it = grid.find(cellKey(cx + dx, cy + dy, cz + dz));
          if (it != grid.end())
            candidates.insert(candidates.end(), it->second.begin(), it->second.end());
        }
    // Index order decides which hits are kept, so scan the candidates as the kernel scans all.
    std::sort(candidates.begin(), candidates.end());
    int* idx = out.data() + j * k;
    std::size_t count = 0;
    for (int i : candidates) {
      if (!insideCylinder(points[static_cast<std::size_t>(i)], c, rotations[j], params)) continue;
      if (count == 0) std::fill(idx, idx + k, i);
      idx[count++] = i;
      if (count == k) break;
    }
  }
  return out;
}

std::vector<Eigen::Vector3f> groupedLocalXyz(std::span<const Eigen::Vector3f> points,
                                             std::span<const Eigen::Vector3f> centres,
                                             std::span<const Eigen::Matrix3f> rotations,
                                             std::span<const int> indices,
                                             const CylinderParams& params) {
  checkSizes(centres.size(), rotations.size(), params);
  const std::size_t k = static_cast<std::size_t>(params.nsample);
  if (indices.size() != centres.size() * k)
    throw Error("GSNet grouping: " + std::to_string(indices.size()) + " indices for " +
                std::to_string(centres.size()) + " centres × " + std::to_string(k));
  std::vector<Eigen::Vector3f> out(indices.size());
  for (std::size_t j = 0; j < centres.size(); ++j) {
    const Eigen::Matrix3f& r = rotations[j];
    for (std::size_t s = 0; s < k; ++s) {
      const int i = indices[j * k + s];
      if (i < 0 || static_cast<std::size_t>(i) >= points.size())
        throw Error("GSNet grouping: index " + std::to_string(i) + " outside " +
                    std::to_string(points.size()) + " points");
      // torch: subtract the centre, divide by the radius, then (1×3)·R.
      const Eigen::Vector3f v = (points[static_cast<std::size_t>(i)] - centres[j]) / params.radius;
      out[j * k + s] = Eigen::Vector3f(v.x() * r(0, 0) + v.y() * r(1, 0) + v.z() * r(2, 0),
                                       v.x() * r(0, 1) + v.y() * r(1, 1) + v.z() * r(2, 1),
                                       v.x() * r(0, 2) + v.y() * r(1, 2) + v.z() * r(2, 2));
    }
  }
  return out;
}

}  // namespace graspscope::gsnet
