// graspscope: engine/graspness/graspness.cpp
#include "engine/graspness/graspness.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/geometry/kd_tree.h"

namespace graspscope {
namespace {
constexpr int kPerView = 12 * 4;
constexpr int kPerPoint = 300 * kPerView;
}  // namespace

bool parseGraspnessMeasure(std::string_view name, GraspnessMeasure& out) {
  if (name == "feasible" || name == "feasible-ratio")
    return out = GraspnessMeasure::FeasibleRatio, true;
  if (name == "mean" || name == "mean-score") return out = GraspnessMeasure::MeanScore, true;
  if (name == "max" || name == "max-score") return out = GraspnessMeasure::MaxScore, true;
  return false;
}

double graspSetGraspness(const float* scores, const std::uint8_t* collision, std::size_t n,
                         double friction, GraspnessMeasure measure) {
  const float thr =
      static_cast<float>(friction);  // the reference compares float32 μ with a Python float
  std::size_t feasible = 0;
  double sum = 0, best = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const float mu = scores[i];
    if (!(mu > 0.f && mu <= thr) || (collision && collision[i])) continue;
    ++feasible;
    const double q = 1.1 - static_cast<double>(mu);
    sum += q;
    best = std::max(best, q);
  }
  switch (measure) {
    case GraspnessMeasure::FeasibleRatio:
      return static_cast<double>(feasible) / static_cast<double>(n);
    case GraspnessMeasure::MeanScore:
      return sum / static_cast<double>(n);
    case GraspnessMeasure::MaxScore:
      return best;
  }
  return 0;
}

void labelPointGraspness(const float* scores, const std::uint8_t* collision, std::size_t points,
                         double friction, GraspnessMeasure measure, double* out) {
  for (std::size_t p = 0; p < points; ++p)
    out[p] =
        graspSetGraspness(scores + p * kPerPoint, collision ? collision + p * kPerPoint : nullptr,
                          kPerPoint, friction, measure);
}

bool normalizeMinMax(std::vector<double>& v) {
  if (v.empty()) return true;
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  const double a = *lo, b = *hi;
  if (!(b > a)) {
    std::fill(v.begin(), v.end(), 0.0);
    return false;
  }
  for (auto& x : v)
    x = (x - a) / (b - a);
  return true;
}

std::vector<int> reindexViews(const Eigen::Matrix3d& r, const std::vector<Eigen::Vector3f>& views) {
  std::vector<Eigen::Vector3f> rotated;
  rotated.reserve(views.size());
  for (const auto& v : views)
    rotated.push_back((r.cast<float>() * v));
  const KdTree3 tree(rotated);
  return tree.nearest(views);
}

std::vector<float> viewGraspness(const float* scores, const std::uint8_t* collision,
                                 const std::vector<int>& viewIndex, double friction,
                                 GraspnessMeasure measure, double epsilon) {
  std::vector<float> g(viewIndex.size());
  for (std::size_t j = 0; j < viewIndex.size(); ++j) {
    const std::size_t k = static_cast<std::size_t>(viewIndex[j]) * kPerView;
    g[j] = static_cast<float>(graspSetGraspness(scores + k, collision ? collision + k : nullptr,
                                                kPerView, friction, measure));
  }
  const auto [lo, hi] = std::minmax_element(g.begin(), g.end());
  const float a = *lo, span = (*hi - *lo) + static_cast<float>(epsilon);
  for (auto& x : g)
    x = (x - a) / span;
  return g;
}

}  // namespace graspscope
