// graspscope: engine/gsnet/approach_views.cpp
#include "engine/gsnet/approach_views.h"

#include <string>

#include "engine/core/error.h"

namespace graspscope::gsnet {
namespace {

const Eigen::Vector3f& viewAt(int index) {
  const auto& views = templateViews();
  if (index < 0 || static_cast<std::size_t>(index) >= views.size())
    throw Error("GSNet view index " + std::to_string(index) + " is outside 0.." +
                std::to_string(views.size() - 1));
  return views[static_cast<std::size_t>(index)];
}

}  // namespace

const std::vector<Eigen::Vector3f>& templateViews() {
  static const std::vector<Eigen::Vector3f> views =
      generateViews(kNumViews, ViewPrecision::Float64);
  return views;
}

std::vector<int> topViewIndices(std::span<const float> viewScores, int numViews) {
  if (numViews < 1 || viewScores.size() % static_cast<std::size_t>(numViews) != 0)
    throw Error("GSNet view scores: " + std::to_string(viewScores.size()) +
                " values are not rows of " + std::to_string(numViews));
  const std::size_t v = static_cast<std::size_t>(numViews);
  std::vector<int> out(viewScores.size() / v);
  for (std::size_t s = 0; s < out.size(); ++s) {
    const float* row = viewScores.data() + s * v;
    std::size_t best = 0;
    for (std::size_t j = 1; j < v; ++j)
      if (row[j] > row[best]) best = j;
    out[s] = static_cast<int>(best);
  }
  return out;
}

std::vector<Eigen::Vector3f> topViewXyz(std::span<const int> viewIndices) {
  std::vector<Eigen::Vector3f> out;
  out.reserve(viewIndices.size());
  for (int i : viewIndices)
    out.push_back(viewAt(i));
  return out;
}

std::vector<Eigen::Matrix3f> topViewRotations(std::span<const int> viewIndices) {
  std::vector<Eigen::Matrix3f> out;
  out.reserve(viewIndices.size());
  for (int i : viewIndices)
    out.push_back(viewpointToMatrix(-viewAt(i).cast<double>(), 0.0));
  return out;
}

}  // namespace graspscope::gsnet
