// graspscope: engine/scene/procedural_scene.cpp
#include "engine/scene/procedural_scene.h"

#include <Eigen/Geometry>
#include <cmath>

namespace graspscope {
namespace {

// Accumulates surface samples with a material colour, baked Lambert shading and a label.
class SceneBuilder {
 public:
  void add(const Eigen::Vector3f& p, const Eigen::Vector3f& normal, const Eigen::Vector3f& albedo,
           int label) {
    const Eigen::Vector3f light = Eigen::Vector3f(0.3f, -0.5f, 0.8f).normalized();
    const float shade = 0.45f + 0.55f * std::max(0.f, normal.normalized().dot(light));
    const Eigen::Vector3f c = (albedo * shade).cwiseMin(1.f);
    cloud_.positions.push_back(p);
    cloud_.colors.push_back({static_cast<std::uint8_t>(c.x() * 255.f + 0.5f),
                             static_cast<std::uint8_t>(c.y() * 255.f + 0.5f),
                             static_cast<std::uint8_t>(c.z() * 255.f + 0.5f)});
    labels_.push_back(static_cast<float>(label));
  }
  PointCloud finish() {
    cloud_.frame = CloudFrame{};
    addHeightField(cloud_);
    cloud_.setField({"label", labels_, true});
    return std::move(cloud_);
  }

 private:
  PointCloud cloud_;
  std::vector<float> labels_;
};

int steps(float length, float spacing) {
  return std::max(1, static_cast<int>(length / spacing));
}

// Samples the five visible faces of a box (its bottom touches the table) with a pose.
void addBox(SceneBuilder& b, const Eigen::Vector3f& size, const Eigen::Isometry3f& pose,
            const Eigen::Vector3f& albedo, int label, float spacing) {
  for (int axis = 0; axis < 3; ++axis) {
    for (int side = 0; side < 2; ++side) {
      if (axis == 2 && side == 0) continue;  // bottom face rests on the table
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      const int nu = steps(size[u], spacing), nv = steps(size[v], spacing);
      Eigen::Vector3f n = Eigen::Vector3f::Zero();
      n[axis] = side ? 1.f : -1.f;
      for (int i = 0; i <= nu; ++i) {
        for (int j = 0; j <= nv; ++j) {
          Eigen::Vector3f p;
          p[axis] = (side ? 0.5f : -0.5f) * size[axis];
          p[u] = (static_cast<float>(i) / nu - 0.5f) * size[u];
          p[v] = (static_cast<float>(j) / nv - 0.5f) * size[v];
          p.z() += 0.5f * size.z();
          b.add(pose * p, pose.linear() * n, albedo, label);
        }
      }
    }
  }
}

void addCylinder(SceneBuilder& b, const Eigen::Vector3f& base, float radius, float height,
                 const Eigen::Vector3f& albedo, int label, float spacing) {
  const int na = steps(2.f * float(M_PI) * radius, spacing), nh = steps(height, spacing);
  for (int i = 0; i < na; ++i) {
    const float a = 2.f * float(M_PI) * static_cast<float>(i) / na;
    const Eigen::Vector3f n(std::cos(a), std::sin(a), 0.f);
    for (int j = 0; j <= nh; ++j)
      b.add(base + radius * n + Eigen::Vector3f(0, 0, height * j / nh), n, albedo, label);
  }
  const int nr = steps(radius, spacing);
  for (int r = 0; r < nr; ++r) {  // top cap as rings
    const float rr = radius * static_cast<float>(r) / nr;
    const int nring = std::max(1, steps(2.f * float(M_PI) * rr, spacing));
    for (int i = 0; i < nring; ++i) {
      const float a = 2.f * float(M_PI) * static_cast<float>(i) / nring;
      b.add(base + Eigen::Vector3f(rr * std::cos(a), rr * std::sin(a), height), {0, 0, 1}, albedo,
            label);
    }
  }
}

void addSphere(SceneBuilder& b, const Eigen::Vector3f& center, float radius,
               const Eigen::Vector3f& albedo, int label, float spacing) {
  const int nl = steps(float(M_PI) * radius, spacing);
  for (int i = 0; i <= nl; ++i) {
    const float polar = float(M_PI) * static_cast<float>(i) / nl;
    const float ring = radius * std::sin(polar);
    const int na = std::max(1, steps(2.f * float(M_PI) * ring, spacing));
    for (int k = 0; k < na; ++k) {
      const float a = 2.f * float(M_PI) * static_cast<float>(k) / na;
      const Eigen::Vector3f n(std::sin(polar) * std::cos(a), std::sin(polar) * std::sin(a),
                              std::cos(polar));
      const Eigen::Vector3f p = center + radius * n;
      if (p.z() >= 0.f) b.add(p, n, albedo, label);
    }
  }
}

}  // namespace

PointCloud makeTableTopScene(const TableTopOptions& options) {
  const float s = options.spacing;
  SceneBuilder b;
  // Table: a light wooden top with a faint checker so the orbit view reads as a plane.
  const int nx = steps(0.8f, s), ny = steps(0.6f, s);
  for (int i = 0; i <= nx; ++i) {
    for (int j = 0; j <= ny; ++j) {
      const float x = -0.4f + 0.8f * i / nx, y = -0.3f + 0.6f * j / ny;
      const bool check =
          (static_cast<int>(std::floor(x / 0.1f)) + static_cast<int>(std::floor(y / 0.1f))) & 1;
      const Eigen::Vector3f wood =
          check ? Eigen::Vector3f(0.80f, 0.68f, 0.52f) : Eigen::Vector3f(0.74f, 0.62f, 0.47f);
      b.add({x, y, 0.f}, {0, 0, 1}, wood, 0);
    }
  }
  Eigen::Isometry3f boxPose = Eigen::Isometry3f::Identity();
  boxPose.translate(Eigen::Vector3f(-0.18f, 0.08f, 0.f));
  boxPose.rotate(Eigen::AngleAxisf(0.35f, Eigen::Vector3f::UnitZ()));
  addBox(b, {0.12f, 0.08f, 0.10f}, boxPose, {0.85f, 0.25f, 0.20f}, 1, s);
  addCylinder(b, {0.05f, 0.12f, 0.f}, 0.035f, 0.14f, {0.20f, 0.45f, 0.85f}, 2, s);
  addSphere(b, {0.16f, -0.08f, 0.05f}, 0.05f, {0.25f, 0.70f, 0.30f}, 3, s);
  Eigen::Isometry3f lying = Eigen::Isometry3f::Identity();
  lying.translate(Eigen::Vector3f(-0.05f, -0.12f, 0.f));
  lying.rotate(Eigen::AngleAxisf(-0.6f, Eigen::Vector3f::UnitZ()));
  addBox(b, {0.16f, 0.05f, 0.04f}, lying, {0.90f, 0.75f, 0.15f}, 4, s);
  return b.finish();
}

}  // namespace graspscope
