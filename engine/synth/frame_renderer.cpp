// graspscope: engine/synth/frame_renderer.cpp
#include "engine/synth/frame_renderer.h"

#include <algorithm>
#include <cmath>

#include "engine/core/error.h"
#include "engine/core/parallel.h"
#include "engine/core/random.h"
#include "engine/synth/shapes.h"

namespace graspscope {

SyntheticScene::SyntheticScene(const std::vector<ObjectModel>& library,
                               std::vector<PlacedObject> objects)
    : objects_(std::move(objects)) {
  for (const auto& o : objects_) {
    const auto it = std::find_if(library.begin(), library.end(),
                                 [&](const ObjectModel& m) { return m.id == o.modelId; });
    if (it == library.end())
      throw Error("scene uses model " + std::to_string(o.modelId) + " that is not in the library");
    models_.push_back(&*it);
    Mesh posed = it->mesh;
    posed.transform(o.objectToTable.topLeftCorner<3, 3>().cast<float>(),
                    o.objectToTable.topRightCorner<3, 1>().cast<float>());
    caster_.addMesh(posed);
  }
  Mesh table = makeBox({1.2f, 1.2f, 0.05f});  // table top at z = 0, like GraspNet's table grid
  table.transform(Eigen::Matrix3f::Identity(), {0.f, 0.f, -0.025f});
  caster_.addMesh(table);
  caster_.commit();
}

namespace {

Eigen::Vector3f shade(const Eigen::Vector3f& albedo, const Eigen::Vector3f& normal,
                      const Eigen::Vector3f& toCamera) {
  const Eigen::Vector3f sun = Eigen::Vector3f(0.3f, -0.4f, 0.87f).normalized();
  const float diffuse = std::max(0.f, normal.dot(sun));
  const float head = std::max(0.f, normal.dot(toCamera));
  return (albedo * (0.25f + 0.5f * diffuse + 0.3f * head)).cwiseMin(1.f);
}

std::uint8_t toByte(float v) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.f, 1.f) * 255.f));
}

}  // namespace

RenderedFrame renderFrame(const SyntheticScene& scene, const PinholeIntrinsics& k,
                          const Eigen::Matrix4d& camToTable, const DepthNoise& noise) {
  RenderedFrame f;
  f.width = k.width;
  f.height = k.height;
  const std::size_t n = static_cast<std::size_t>(k.width) * k.height;
  f.depthMm.assign(n, 0);
  f.color.assign(n, Rgb8{});
  f.label.assign(n, 0);
  const Eigen::Matrix3d r = camToTable.topLeftCorner<3, 3>();
  const Eigen::Vector3f origin = camToTable.topRightCorner<3, 1>().cast<float>();
  const Eigen::Vector3f cameraZ = r.col(2).cast<float>();
  const Eigen::Vector3f tableColor(0.12f, 0.42f, 0.40f);  // GraspNet's green-teal table cloth
  const float cosDrop = static_cast<float>(std::cos(noise.grazingDropDeg * M_PI / 180.0));
  parallelFor(
      static_cast<std::size_t>(k.height),
      [&](std::size_t v0, std::size_t v1) {
        for (std::size_t v = v0; v < v1; ++v) {
          SplitMix64 rng(noise.seed * 0x9E3779B97F4A7C15ull +
                         v);  // per row: deterministic with any threading
          for (int u = 0; u < k.width; ++u) {
            const Eigen::Vector3d dirCam((u - k.cx) / k.fx, (static_cast<double>(v) - k.cy) / k.fy,
                                         1.0);
            const Eigen::Vector3f dir = (r * dirCam).normalized().cast<float>();
            const RayHit hit = scene.caster().cast(origin, dir, 1e-4f);
            if (!hit.hit) continue;
            const float depth = dir.dot(cameraZ) * hit.t;  // z in the camera frame
            double z = depth;
            if (noise.enabled) {
              if (std::fabs(hit.normal.dot(dir)) < cosDrop)
                continue;  // grazing: the sensor sees nothing
              const double u1 = std::max(rng.uniform(), 1e-12), u2 = rng.uniform();
              const double gauss = std::sqrt(-2 * std::log(u1)) * std::cos(2 * M_PI * u2);
              z += gauss * noise.sigmaAt1m * z * z;
            }
            const long mm = std::lround(z * 1000.0);
            if (mm <= 0 || mm > 65535) continue;
            const std::size_t i =
                v * static_cast<std::size_t>(k.width) + static_cast<std::size_t>(u);
            f.depthMm[i] = static_cast<std::uint16_t>(mm);
            const bool table = hit.mesh == scene.tableMesh();
            const Eigen::Vector3f albedo =
                table ? tableColor : scene.model(static_cast<std::size_t>(hit.mesh)).color;
            const Eigen::Vector3f c = shade(albedo, hit.normal, -dir);
            f.color[i] = {toByte(c.x()), toByte(c.y()), toByte(c.z())};
            f.label[i] = table
                             ? 0
                             : static_cast<std::uint8_t>(
                                   scene.objects()[static_cast<std::size_t>(hit.mesh)].modelId + 1);
          }
        }
      },
      8);
  return f;
}

}  // namespace graspscope
