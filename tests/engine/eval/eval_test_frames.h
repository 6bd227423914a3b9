// graspscope: tests/engine/eval/eval_test_frames.h — hand-built evaluation frames: boxes whose
// sampled points sit on a lattice of cell centres (never on a gripper boundary), a flat table grid
// and the precision@k table of reference §4.3 step 10, written out from its definition.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <memory>
#include <vector>

#include "engine/eval/grasp_evaluation.h"
#include "engine/synth/shapes.h"
#include "tests/support/scene_grasps.h"

namespace graspscope::test {

/// A box centred on its model origin: points at the centres of `spacing` cells on each face
/// (a 0.06 × 0.06 × 0.04 box at 0.01 gives 168 points, coordinates ±0.005, ±0.015, ...), and
/// the box mesh for the contacts.
inline EvalModel boxModel(int id, const Eigen::Vector3d& size, double spacing = 0.01) {
  EvalModel m;
  m.modelId = id;
  const Eigen::Vector3d h = size / 2;
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    const long nu = std::lround(size[u] / spacing), nv = std::lround(size[v] / spacing);
    for (double side : {-1.0, 1.0})
      for (long i = 0; i < nu; ++i)
        for (long j = 0; j < nv; ++j) {
          Eigen::Vector3d p;
          p[axis] = side * h[axis];
          p[u] = -h[u] + (static_cast<double>(i) + 0.5) * spacing;
          p[v] = -h[v] + (static_cast<double>(j) + 0.5) * spacing;
          m.sampledPoints.push_back(p);
        }
  }
  auto caster = std::make_shared<RayCaster>();
  caster->addMesh(makeBox(size.cast<float>()));
  caster->commit();
  m.mesh = std::move(caster);
  return m;
}

/// The standard test box: 6 × 6 cm footprint, 4 cm tall (top face at z = 0.02 unposed).
inline EvalModel standardBox(int id = 0) {
  return boxModel(id, Eigen::Vector3d(0.06, 0.06, 0.04));
}

inline Eigen::Matrix4d translation(const Eigen::Vector3d& t) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 1>(0, 3) = t;
  return m;
}

/// A flat table at height z: x, y = ±0.0025, ±0.0075, ... up to ±halfExtent (5 mm spacing).
inline std::vector<Eigen::Vector3d> flatTable(double z, double halfExtent = 0.15) {
  std::vector<Eigen::Vector3d> t;
  const long n = std::lround(halfExtent / 0.005);
  for (long i = -n; i < n; ++i)
    for (long j = -n; j < n; ++j)
      t.emplace_back((static_cast<double>(i) + 0.5) * 0.005, (static_cast<double>(j) + 0.5) * 0.005,
                     z);
  return t;
}

/// A top-down grasp (approach −z) closing along yaw `yawDeg` (0: world x), depth 2 cm.
inline Grasp topDown(const Eigen::Vector3d& point, double yawDeg, double width, double score,
                     double depth = 0.02) {
  Grasp g = topDownGrasp(point, yawDeg * M_PI / 180, width, score);
  g.depth = depth;
  return g;
}

/// Precision@k per friction for grasps whose graspnetAPI scores (the μ, or −1), in the order of
/// their predicted scores, are `mus`: row k − 1 counts the first k with 0 < μ ≤ μ_j over k.
inline std::vector<std::array<double, 6>> expectedAccuracy(const std::vector<double>& mus,
                                                           std::size_t topK = 50) {
  std::vector<std::array<double, 6>> rows(topK);
  for (std::size_t j = 0; j < 6; ++j) {
    int good = 0;
    for (std::size_t k = 0; k < topK; ++k) {
      if (k < mus.size() && mus[k] > 0 && mus[k] <= kEvalFrictions[j] + 1e-9) ++good;
      rows[k][j] = good / static_cast<double>(k + 1);
    }
  }
  return rows;
}

/// The harmonic number H_n (the AP of one success at rank 1 is H_50 / 50).
inline double harmonic(int n) {
  double h = 0;
  for (int k = 1; k <= n; ++k)
    h += 1.0 / k;
  return h;
}

}  // namespace graspscope::test
