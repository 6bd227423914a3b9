// graspscope: tests/engine/gsnet/net/gsnet_synthetic.h — hand-built GSNet inputs for the pipeline
// tests: boxes standing on a table seen from above, with synthetic grasp labels.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <vector>

#include "engine/gsnet/gsnet_api.h"
#include "engine/gsnet/gsnet_constants.h"

namespace graspscope::gsnet::testing {

inline float uniform(std::mt19937& rng, float lo, float hi) {
  return lo + (hi - lo) * static_cast<float>(rng() >> 8) / static_cast<float>(1u << 24);
}

/// A table plane at z = 0.6 m (camera looks along +z) with `boxes` boxes 4–8 cm wide and
/// 3–6 cm tall on it; half the points on the table, half on the boxes' top and side faces.
/// Graspness labels: top faces 0.6, sides 0.3, table 0. Each box is an object with the identity
/// rotation (label views need no re-indexing, so the labels are easy to learn) and `labelPoints`
/// label points whose μ depends only on (view, angle): view ≡ 0 mod 3 has no grasp, otherwise
/// μ = 0.2·(1 + (view + angle) mod 5); widths 0.02 + 0.015·depth (≤ 0.1).
inline TrainingSample boxScene(std::uint32_t seed, int numPoints, int boxes = 2,
                               float tableHalf = 0.2f, int labelPoints = 40) {
  std::mt19937 rng(seed);
  TrainingSample s;
  const int onTable = numPoints / 2;
  for (int i = 0; i < onTable; ++i)
    s.points.emplace_back(uniform(rng, -tableHalf, tableHalf), uniform(rng, -tableHalf, tableHalf),
                          0.6f);
  s.graspness.assign(onTable, 0.0f);
  s.objectness.assign(onTable, 0);
  const int perBox = (numPoints - onTable) / boxes;
  for (int b = 0; b < boxes; ++b) {
    const float hx = uniform(rng, 0.02f, 0.04f), hy = uniform(rng, 0.02f, 0.04f),
                hz = uniform(rng, 0.015f, 0.03f);
    // Boxes on a row so they never overlap.
    const float span = 2.0f * (tableHalf - 0.05f) / static_cast<float>(boxes);
    const Eigen::Vector3f centre(-tableHalf + 0.05f + span * (static_cast<float>(b) + 0.5f),
                                 uniform(rng, -0.05f, 0.05f), 0.6f - hz);
    TrainingObject object;
    object.pose.setIdentity();
    object.pose.col(3) = centre;
    const int count = b + 1 == boxes ? numPoints - static_cast<int>(s.points.size()) : perBox;
    for (int i = 0; i < count; ++i) {
      const int face = static_cast<int>(rng() % 3);  // 0 top, 1 x sides, 2 y sides
      const float u = uniform(rng, -1, 1), v = uniform(rng, -1, 1), side = (rng() % 2) ? 1 : -1;
      Eigen::Vector3f local = face == 0   ? Eigen::Vector3f(u * hx, v * hy, -hz)
                              : face == 1 ? Eigen::Vector3f(side * hx, u * hy, v * hz)
                                          : Eigen::Vector3f(u * hx, side * hy, v * hz);
      s.points.push_back(centre + local);
      s.graspness.push_back(face == 0 ? 0.6f : 0.3f);
      s.objectness.push_back(1);
      if (static_cast<int>(object.points.size()) < labelPoints) object.points.push_back(local);
    }
    const std::size_t np = object.points.size();
    object.scores.resize(np * kGraspsPerPoint);
    object.widths.resize(np * kGraspsPerPoint);
    for (std::size_t p = 0; p < np; ++p)
      for (int view = 0; view < kNumViews; ++view)
        for (int a = 0; a < kNumAngles; ++a)
          for (int d = 0; d < kNumDepths; ++d) {
            const std::size_t k = p * kGraspsPerPoint + view * kGraspsPerView + a * kNumDepths + d;
            object.scores[k] = view % 3 == 0 ? 0.0f : 0.2f * static_cast<float>(1 + (view + a) % 5);
            object.widths[k] = 0.02f + 0.015f * static_cast<float>(d);
          }
    s.objects.push_back(std::move(object));
  }
  return s;
}

}  // namespace graspscope::gsnet::testing
