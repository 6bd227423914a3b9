// graspscope: engine/annotation/posed_scene.cpp
#include "engine/annotation/posed_scene.h"

#include <cmath>
#include <cstdio>
#include <limits>

#include "engine/core/error.h"
#include "engine/core/parallel.h"
#include "engine/geometry/mesh_sampling.h"
#include "engine/geometry/ray_caster.h"

namespace graspscope {
namespace {

Mesh posed(const Mesh& m, const Eigen::Matrix4d& t) {
  Mesh out = m;
  const Eigen::Matrix3f r = t.topLeftCorner<3, 3>().cast<float>();
  const Eigen::Vector3f s = t.topRightCorner<3, 1>().cast<float>();
  for (auto& v : out.vertices)
    v = r * v + s;
  return out;
}

}  // namespace

PosedSceneImages renderPosedScene(const std::vector<PosedMesh>& objects, const RgbdFrame& f,
                                  double tolerance) {
  RayCaster caster;
  for (const auto& o : objects) {
    if (o.modelId < 0 || o.modelId > 254)
      throw Error("model " + std::to_string(o.modelId) +
                  " cannot be written into an 8-bit label image (ids 0-254)");
    caster.addMesh(posed(*o.mesh, o.toCamera));
  }
  caster.commit();
  const std::size_t n = f.pixelCount();
  PosedSceneImages out;
  out.label.assign(n, 0);
  out.object.assign(n, -1);
  out.conflict.assign(n, 0);
  const auto& k = f.intrinsics;
  std::vector<std::vector<std::size_t>> explained(static_cast<std::size_t>(f.height)),
      conflicts(static_cast<std::size_t>(f.height));
  parallelFor(
      static_cast<std::size_t>(f.height),
      [&](std::size_t v0, std::size_t v1) {
        for (std::size_t v = v0; v < v1; ++v) {
          explained[v].assign(objects.size(), 0);
          conflicts[v].assign(objects.size(), 0);
          for (int u = 0; u < f.width; ++u) {
            const Eigen::Vector3d d((u - k.cx) / k.fx, (static_cast<double>(v) - k.cy) / k.fy, 1);
            const Eigen::Vector3f dir = d.normalized().cast<float>();
            const RayHit hit = caster.cast(Eigen::Vector3f::Zero(), dir, 1e-4f);
            if (!hit.hit) continue;
            const std::size_t i =
                v * static_cast<std::size_t>(f.width) + static_cast<std::size_t>(u);
            const double meshZ = double(dir.z()) * hit.t;
            const double seenZ = f.depth[i] / f.factorDepth;
            const auto obj = static_cast<std::size_t>(hit.mesh);
            if (f.depth[i] > 0 && seenZ < meshZ - tolerance) continue;  // an unposed occluder
            out.label[i] = static_cast<std::uint8_t>(objects[obj].modelId + 1);
            out.object[i] = static_cast<std::int16_t>(obj);
            if (f.depth[i] == 0) continue;
            if (seenZ > meshZ + tolerance) {
              out.conflict[i] = 1;
              ++conflicts[v][obj];
            } else {
              ++explained[v][obj];
            }
          }
        }
      },
      8);
  out.explained.assign(objects.size(), 0);
  out.conflicts.assign(objects.size(), 0);
  for (std::size_t v = 0; v < explained.size(); ++v)
    for (std::size_t o = 0; o < objects.size(); ++o) {
      out.explained[o] += explained[v][o];
      out.conflicts[o] += conflicts[v][o];
    }
  return out;
}

std::vector<PoseIssue> poseIssues(const std::vector<PosedMesh>& objects,
                                  const Eigen::Matrix4d& cameraToTable, double belowTolerance,
                                  double insideShare) {
  std::vector<PoseIssue> issues;
  std::vector<Mesh> inTable;
  for (const auto& o : objects)
    inTable.push_back(posed(*o.mesh, cameraToTable * o.toCamera));
  char buf[160];
  for (std::size_t i = 0; i < objects.size(); ++i) {
    double lowest = std::numeric_limits<double>::infinity();
    for (const auto& v : inTable[i].vertices)
      lowest = std::min(lowest, double(v.z()));
    if (lowest < -belowTolerance) {
      std::snprintf(buf, sizeof buf, "%.0f mm under the table", -lowest * 1000);
      issues.push_back({i, buf});
    }
  }
  for (std::size_t j = 0; j < objects.size(); ++j) {
    RayCaster other;
    other.addMesh(inTable[j]);
    other.commit();
    for (std::size_t i = 0; i < objects.size(); ++i) {
      if (i == j) continue;
      const auto samples = sampleSurfaceEven(inTable[i], 0.004f, 1);
      if (samples.empty()) continue;
      std::size_t inside = 0;
      for (const auto& s : samples)
        inside += other.inside(s.point) ? 1 : 0;
      const double share = double(inside) / double(samples.size());
      if (share > insideShare) {
        std::snprintf(buf, sizeof buf, "%.0f %% inside object %zu (model %03d)", 100 * share, j,
                      objects[j].modelId);
        issues.push_back({i, buf});
      }
    }
  }
  return issues;
}

}  // namespace graspscope
