// graspscope: engine/gsnet/training_labels.cpp
#include "engine/gsnet/training_labels.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "engine/core/error.h"
#include "engine/geometry/kd_tree.h"
#include "engine/graspness/graspness.h"

namespace graspscope::gsnet {
namespace {

void checkObject(const ObjectGraspLabels& o, std::size_t i) {
  const std::size_t want = o.points.size() * kGraspsPerPoint;
  if (o.scores.size() != want || o.widths.size() != want)
    throw Error("GSNet labels: object " + std::to_string(i) + " has " +
                std::to_string(o.points.size()) + " points, so wants " + std::to_string(want) +
                " scores and widths, not " + std::to_string(o.scores.size()) + " and " +
                std::to_string(o.widths.size()));
}

// Offset of (label point, label view) in an object's Np × 300 × 48 arrays.
std::size_t cellOffset(int point, int view) {
  return (static_cast<std::size_t>(point) * kNumViews + static_cast<std::size_t>(view)) *
         kGraspsPerView;
}

}  // namespace

std::vector<int> reindexLabelViews(const Eigen::Matrix3f& poseRotation) {
  // The ground-truth view landscape re-indexes the same way; one implementation for both.
  return reindexViews(poseRotation.cast<double>(), templateViews());
}

SeedGraspLabels assignSeedLabels(std::span<const ObjectGraspLabels> objects,
                                 std::span<const Eigen::Vector3f> seeds) {
  SeedGraspLabels out;
  const auto& views = templateViews();
  // Template rotations are pose independent: viewpoint_matrix(−v_k, 0) once per view.
  std::vector<Eigen::Matrix3f> templateRot;
  templateRot.reserve(views.size());
  for (const Eigen::Vector3f& v : views)
    templateRot.push_back(viewpointToMatrix(-v.cast<double>(), 0.0));

  std::vector<Eigen::Vector3f> merged;
  std::vector<std::pair<int, int>> owner;  // merged row → (object, label point)
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const ObjectGraspLabels& o = objects[i];
    checkObject(o, i);
    const Eigen::Matrix3f r = o.pose.leftCols<3>();
    const Eigen::Vector3f t = o.pose.col(3);
    out.viewIndex.push_back(reindexLabelViews(r));
    std::vector<Eigen::Matrix3f> rot;
    rot.reserve(views.size());
    for (int k : out.viewIndex.back())
      rot.push_back(r * templateRot[static_cast<std::size_t>(k)]);
    out.viewRotations.push_back(std::move(rot));
    for (std::size_t p = 0; p < o.points.size(); ++p) {
      merged.push_back(r * o.points[p] + t);
      owner.emplace_back(static_cast<int>(i), static_cast<int>(p));
    }
  }
  if (seeds.empty()) return out;
  if (merged.empty()) throw Error("GSNet labels: the sample has seeds but no label points");

  const KdTree3 tree(merged);
  const std::vector<Eigen::Vector3f> queries(seeds.begin(), seeds.end());
  const std::vector<int> nearest = tree.nearest(queries);
  out.viewGraspness.resize(seeds.size() * kNumViews);
  for (std::size_t s = 0; s < seeds.size(); ++s) {
    const auto [obj, point] = owner[static_cast<std::size_t>(nearest[s])];
    out.object.push_back(obj);
    out.labelPoint.push_back(point);
    out.points.push_back(merged[static_cast<std::size_t>(nearest[s])]);

    const ObjectGraspLabels& o = objects[static_cast<std::size_t>(obj)];
    const std::vector<int>& viewIndex = out.viewIndex[static_cast<std::size_t>(obj)];
    float* g = out.viewGraspness.data() + s * kNumViews;
    for (int j = 0; j < kNumViews; ++j) {
      const float* mu = o.scores.data() + cellOffset(point, viewIndex[static_cast<std::size_t>(j)]);
      int valid = 0;
      for (int c = 0; c < kGraspsPerView; ++c)
        valid += mu[c] > 0.0f && mu[c] <= kViewFrictionThreshold;
      g[j] = static_cast<float>(valid) / static_cast<float>(kGraspsPerView);
    }
    const auto [lo, hi] = std::minmax_element(g, g + kNumViews);
    const float low = *lo, span = *hi - *lo + 1e-5f;
    for (int j = 0; j < kNumViews; ++j)
      g[j] = (g[j] - low) / span;
  }
  return out;
}

MatchedGraspLabels matchTopViews(const SeedGraspLabels& labels,
                                 std::span<const ObjectGraspLabels> objects,
                                 std::span<const int> topViews) {
  const std::size_t m = labels.object.size();
  if (topViews.size() != m)
    throw Error("GSNet label matching: " + std::to_string(m) + " seeds but " +
                std::to_string(topViews.size()) + " top views");
  if (objects.size() != labels.viewIndex.size())
    throw Error("GSNet label matching: labels were assigned for " +
                std::to_string(labels.viewIndex.size()) + " objects, not " +
                std::to_string(objects.size()));
  MatchedGraspLabels out;
  out.scores.resize(m * kGraspsPerView);
  out.widths.resize(m * kGraspsPerView);
  out.viewRotations.reserve(m);
  for (std::size_t s = 0; s < m; ++s) {
    const int view = topViews[s];
    if (view < 0 || view >= kNumViews)
      throw Error("GSNet label matching: view index " + std::to_string(view) + " of seed " +
                  std::to_string(s) + " is outside 0..299");
    const std::size_t obj = static_cast<std::size_t>(labels.object[s]);
    const ObjectGraspLabels& o = objects[obj];
    const std::size_t at =
        cellOffset(labels.labelPoint[s], labels.viewIndex[obj][static_cast<std::size_t>(view)]);
    for (std::size_t c = 0; c < static_cast<std::size_t>(kGraspsPerView); ++c) {
      const float mu = o.scores[at + c], w = o.widths[at + c];
      // The score mask: keep μ only where 0 < μ and width ≤ 0.1 (compared in float32).
      out.scores[s * kGraspsPerView + c] = (mu > 0.0f && w <= kGraspMaxWidth) ? mu : 0.0f;
      out.widths[s * kGraspsPerView + c] = w;
    }
    out.viewRotations.push_back(labels.viewRotations[obj][static_cast<std::size_t>(view)]);
  }
  return out;
}

ScoreTargetRange toScoreTargets(std::span<const std::span<float>> batch) {
  ScoreTargetRange r;
  float uMax = -std::numeric_limits<float>::infinity();
  float uMin = std::numeric_limits<float>::infinity();
  bool any = false;
  for (const std::span<float>& sample : batch)
    for (float mu : sample) {
      any = true;
      uMax = std::max(uMax, mu);
      if (mu > 0.0f) {
        uMin = std::min(uMin, mu);
        ++r.positives;
      }
    }
  if (!any) return r;
  r.uMax = uMax;
  if (r.positives == 0) return r;
  r.uMin = uMin;
  const float denominator = std::log(uMax / uMin) + 1e-6f;
  for (const std::span<float>& sample : batch)
    for (float& mu : sample)
      if (mu > 0.0f) mu = std::log(uMax / mu) / denominator;
  return r;
}

}  // namespace graspscope::gsnet
