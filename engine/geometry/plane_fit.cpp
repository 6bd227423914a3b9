// graspscope: engine/geometry/plane_fit.cpp
#include "engine/geometry/plane_fit.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>

#include "engine/core/random.h"

namespace graspscope {

std::optional<Plane> fitDominantPlane(const std::vector<Eigen::Vector3f>& points,
                                      const PlaneFitOptions& o) {
  if (points.size() < 3) return std::nullopt;
  SplitMix64 rng(o.seed);
  std::vector<Eigen::Vector3f> sample;
  const std::size_t n = std::min(o.sampleSize, points.size());
  sample.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    sample.push_back(points[rng.below(points.size())]);

  std::size_t bestCount = 0;
  Plane best;
  for (int it = 0; it < o.iterations; ++it) {
    const Eigen::Vector3f& a = sample[rng.below(n)];
    const Eigen::Vector3f& b = sample[rng.below(n)];
    const Eigen::Vector3f& c = sample[rng.below(n)];
    Eigen::Vector3f normal = (b - a).cross(c - a);
    const float len = normal.norm();
    if (len < 1e-9f) continue;
    normal /= len;
    const Plane candidate{normal, -normal.dot(a)};
    std::size_t count = 0;
    for (const auto& p : sample)
      count += std::fabs(candidate.signedDistance(p)) < o.inlierDistance ? 1 : 0;
    if (count > bestCount) {
      bestCount = count;
      best = candidate;
    }
  }
  if (bestCount < o.minInlierFraction * static_cast<float>(n)) return std::nullopt;

  // Least-squares refinement: the normal is the smallest principal axis of the inliers.
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> inliers;
  for (const auto& p : sample)
    if (std::fabs(best.signedDistance(p)) < o.inlierDistance) inliers.push_back(p.cast<double>());
  for (const auto& p : inliers)
    mean += p;
  mean /= static_cast<double>(inliers.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : inliers)
    cov += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  Eigen::Vector3f normal = eig.eigenvectors().col(0).cast<float>().normalized();
  if (normal.dot(best.normal) < 0) normal = -normal;
  return Plane{normal, -normal.dot(mean.cast<float>())};
}

}  // namespace graspscope
