// graspscope: engine/synth/object_library.cpp
#include "engine/synth/object_library.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "engine/core/error.h"
#include "engine/synth/more_shapes.h"
#include "engine/synth/shapes.h"

namespace graspscope {
namespace {

constexpr float kPi = 3.14159265358979323846f;
// Every model uses the default density; rests below rely on it.
constexpr const Tessellation& kTess = synth::kLibraryTess;
using synth::facingDown;
using synth::firstSideFacet;
using synth::flipAboutX;
using synth::uniformIn;

/// Linear RGB from hue/saturation/value, all in [0, 1].
Eigen::Vector3f hsv(float h, float s, float v) {
  const float h6 = 6.f * (h - std::floor(h));
  const int sector = std::min(5, static_cast<int>(h6));
  const float f = h6 - static_cast<float>(sector);
  const float p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  switch (sector) {
    case 0:
      return {v, t, p};
    case 1:
      return {q, v, p};
    case 2:
      return {p, v, t};
    case 3:
      return {p, q, v};
    case 4:
      return {t, p, v};
    default:
      return {v, p, q};
  }
}

Mesh makeMug(SplitMix64& rng) {
  const float radius = uniformIn(rng, 0.035f, 0.048f), height = uniformIn(rng, 0.07f, 0.11f);
  // A solid cup body, slightly tapered toward its foot like most mugs.
  Mesh mesh = makeLathe({{0.88f * radius, -0.5f * height},
                         {0.95f * radius, -0.5f * height + 0.004f},
                         {radius, 0.5f * height}},
                        kTess);
  // The handle: a half ellipse in the xz plane whose hemispherical ends are buried in the body
  // wall, so the union stays closed component by component; it clears the table when upright.
  const float tube = uniformIn(rng, 0.005f, 0.0075f), gap = uniformIn(rng, 0.012f, 0.018f);
  const float cx = 0.95f * radius - 1.5f * tube;
  const float ax = radius - cx + tube + gap;
  const float zc = 0.05f * height;
  const float az =
      std::min(uniformIn(rng, 0.28f, 0.36f) * height, 0.5f * height - 0.008f - tube - zc);
  std::vector<Eigen::Vector3f> path;
  constexpr int kSteps = 20;
  for (int k = 0; k <= kSteps; ++k) {
    const float a = -0.5f * kPi + kPi * static_cast<float>(k) / kSteps;
    path.emplace_back(cx + ax * std::cos(a), 0.f, zc + az * std::sin(a));
  }
  mesh.append(makeTube(path, tube, kTess));
  return mesh;
}

Mesh makeBottle(SplitMix64& rng) {
  const float radius = uniformIn(rng, 0.025f, 0.04f), height = uniformIn(rng, 0.12f, 0.19f);
  const float neck = std::max(0.009f, uniformIn(rng, 0.35f, 0.5f) * radius);
  const float bodyTop = -0.5f * height + uniformIn(rng, 0.45f, 0.58f) * height;
  const float shoulderTop = bodyTop + uniformIn(rng, 0.10f, 0.18f) * height;
  const float capBottom = 0.5f * height - uniformIn(rng, 0.012f, 0.018f);
  const float cap = neck + 0.0015f;
  std::vector<Eigen::Vector2f> profile = {
      {0.92f * radius, -0.5f * height}, {radius, -0.5f * height + 0.004f}, {radius, bodyTop}};
  // The shoulder eases from the body into the neck along half a cosine wave.
  constexpr int kShoulder = 6;
  for (int k = 1; k <= kShoulder; ++k) {
    const float s = static_cast<float>(k) / kShoulder;
    const float w = 0.5f * (1 + std::cos(kPi * s));
    profile.emplace_back(neck + (radius - neck) * w, bodyTop + (shoulderTop - bodyTop) * s);
  }
  profile.emplace_back(neck, capBottom);
  profile.emplace_back(cap, capBottom);
  profile.emplace_back(cap, 0.5f * height);
  return makeLathe(profile, kTess);
}

Mesh makeBanana(SplitMix64& rng) {
  const float length = uniformIn(rng, 0.11f, 0.15f), span = uniformIn(rng, 60.f, 100.f) * kPi / 180;
  const float tube = uniformIn(rng, 0.014f, 0.019f), bend = length / span;
  // An arc in the xy plane, so the identity rest lies it down with its bend horizontal.
  std::vector<Eigen::Vector3f> path;
  constexpr int kSteps = 24;
  for (int k = 0; k <= kSteps; ++k) {
    const float a = 0.5f * (kPi - span) + span * static_cast<float>(k) / kSteps;
    path.emplace_back(bend * std::cos(a), bend * std::sin(a), 0.f);
  }
  return makeTube(path, tube, kTess);
}

/// Builds the mesh of `kind` and its rests, both in the frame before re-centring.
void buildShape(ShapeKind kind, SplitMix64& rng, Mesh& mesh, std::vector<Eigen::Matrix3f>& rests) {
  const Eigen::Matrix3f up = Eigen::Matrix3f::Identity();
  const auto take = [&](synth::RestingShape s) {
    mesh = std::move(s.mesh);
    rests = std::move(s.rests);
  };
  switch (kind) {
    case ShapeKind::Box: {
      // One draw per statement: the order of evaluating function arguments is unspecified.
      const float x = uniformIn(rng, 0.04f, 0.10f), y = uniformIn(rng, 0.04f, 0.10f);
      mesh = makeBox({x, y, uniformIn(rng, 0.03f, 0.16f)});
      rests = {up, flipAboutX()};
      for (const Eigen::Vector3f& n : {Eigen::Vector3f(1, 0, 0), Eigen::Vector3f(-1, 0, 0),
                                       Eigen::Vector3f(0, 1, 0), Eigen::Vector3f(0, -1, 0)})
        rests.push_back(facingDown(n));
      return;
    }
    case ShapeKind::Cylinder: {
      const float radius = uniformIn(rng, 0.02f, 0.045f);
      mesh = makeCylinder(radius, uniformIn(rng, 0.04f, 0.18f), kTess);
      rests = {up, facingDown(firstSideFacet())};
      return;
    }
    case ShapeKind::Sphere:
      mesh = makeSphere(uniformIn(rng, 0.025f, 0.045f), kTess);
      rests = {up};
      return;
    case ShapeKind::Capsule: {
      // Standing on a hemisphere is an unstable balance, so a capsule only lies.
      const float radius = uniformIn(rng, 0.015f, 0.03f);
      mesh = makeCapsule(radius, uniformIn(rng, 0.03f, 0.10f), kTess);
      rests = {facingDown(firstSideFacet())};
      return;
    }
    case ShapeKind::Cone: {
      const float radius = uniformIn(rng, 0.025f, 0.05f), height = uniformIn(rng, 0.05f, 0.14f);
      mesh = makeCone(radius, height, kTess);
      // On its side, the facet (apex, first two rim vertices) lies flat; its normal is the
      // side facet direction tilted up by the slope of the cone.
      const Eigen::Vector3f m = firstSideFacet();
      rests = {up, facingDown(height * m + radius * m.x() * Eigen::Vector3f::UnitZ())};
      return;
    }
    case ShapeKind::Torus: {
      const float major = uniformIn(rng, 0.03f, 0.055f);
      mesh = makeTorus(major, std::min(uniformIn(rng, 0.01f, 0.018f), 0.5f * major), kTess);
      rests = {up};
      return;
    }
    case ShapeKind::Mug:
      mesh = makeMug(rng);
      rests = {up};
      return;
    case ShapeKind::Bottle:
      mesh = makeBottle(rng);
      rests = {up, facingDown(firstSideFacet())};
      return;
    case ShapeKind::Banana:
      mesh = makeBanana(rng);
      rests = {up, flipAboutX()};
      return;
    case ShapeKind::Wedge:
      return take(synth::makeRandomWedge(rng));
    case ShapeKind::HexPrism:
      return take(synth::makeRandomHexPrism(rng));
    case ShapeKind::Ellipsoid:
      return take(synth::makeRandomEllipsoid(rng));
    case ShapeKind::Bowl:
      return take(synth::makeRandomBowl(rng));
    case ShapeKind::Hammer:
      return take(synth::makeRandomHammer(rng));
    case ShapeKind::Disc:
      return take(synth::makeRandomDisc(rng));
    case ShapeKind::LBracket:
      return take(synth::makeRandomLBracket(rng));
  }
  throw Error("makeObjectModel: unknown shape kind");
}

/// Counter-clockwise convex hull (Andrew's monotone chain) without collinear points.
std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() != b.x() ? a.x() < b.x() : a.y() < b.y();
  });
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return p;
  const auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a,
                        const Eigen::Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  std::vector<Eigen::Vector2d> hull(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p[i]) <= 0)
      --k;
    hull[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], p[i]) <= 0)
      --k;
    hull[k++] = p[i];
  }
  hull.resize(k - 1);
  return hull;
}

}  // namespace

const char* shapeKindName(ShapeKind kind) {
  switch (kind) {
    case ShapeKind::Box:
      return "box";
    case ShapeKind::Cylinder:
      return "cylinder";
    case ShapeKind::Sphere:
      return "sphere";
    case ShapeKind::Capsule:
      return "capsule";
    case ShapeKind::Cone:
      return "cone";
    case ShapeKind::Torus:
      return "torus";
    case ShapeKind::Mug:
      return "mug";
    case ShapeKind::Bottle:
      return "bottle";
    case ShapeKind::Banana:
      return "banana";
    case ShapeKind::Wedge:
      return "wedge";
    case ShapeKind::HexPrism:
      return "hex_prism";
    case ShapeKind::Ellipsoid:
      return "ellipsoid";
    case ShapeKind::Bowl:
      return "bowl";
    case ShapeKind::Hammer:
      return "hammer";
    case ShapeKind::Disc:
      return "disc";
    case ShapeKind::LBracket:
      return "l_bracket";
  }
  return "unknown";
}

ObjectModel makeObjectModel(int id, ShapeKind kind, SplitMix64& rng) {
  ObjectModel model;
  model.id = id;
  model.kind = kind;
  char name[64];
  std::snprintf(name, sizeof name, "%s_%03d", shapeKindName(kind), id);
  model.name = name;
  buildShape(kind, rng, model.mesh, model.restRotations);
  model.mesh.transform(Eigen::Matrix3f::Identity(), -model.mesh.bounds().center());
  // Hues step by the golden ratio so neighbouring ids never look alike.
  const float hue = 0.07f + 0.618034f * static_cast<float>(id);
  const float saturation = uniformIn(rng, 0.75f, 0.9f);
  model.color = hsv(hue, saturation, uniformIn(rng, 0.8f, 0.95f));
  return model;
}

std::vector<ObjectModel> makeObjectLibrary(int count, std::uint64_t seed) {
  if (count < 0) throw Error("makeObjectLibrary: count must be >= 0");
  std::vector<ObjectModel> models;
  models.reserve(static_cast<std::size_t>(count));
  for (int id = 0; id < count; ++id) {
    // One stream per model, so a model does not change when the library grows.
    SplitMix64 rng(
        SplitMix64(seed ^ (0xD1B54A32D192ED03ull * static_cast<std::uint64_t>(id + 1))).next());
    models.push_back(makeObjectModel(id, static_cast<ShapeKind>(id % kShapeKindCount), rng));
  }
  return models;
}

bool isStableRest(const Mesh& mesh, const Eigen::Matrix3f& rotation, float tolerance) {
  if (!(tolerance > 0)) throw Error("isStableRest: tolerance must be positive");
  if (mesh.vertices.empty()) return false;
  const Eigen::Matrix3d r = rotation.cast<double>();
  std::vector<Eigen::Vector3d> rotated;
  rotated.reserve(mesh.vertices.size());
  double lowest = INFINITY;
  for (const auto& v : mesh.vertices) {
    rotated.push_back(r * v.cast<double>());
    lowest = std::min(lowest, rotated.back().z());
  }
  std::vector<Eigen::Vector2d> support;
  for (const auto& p : rotated)
    if (p.z() <= lowest + tolerance) support.push_back(p.head<2>());
  const Eigen::Vector2d com = (r * mesh.centroid()).head<2>();
  const std::vector<Eigen::Vector2d> hull = convexHull(support);

  double width = 0;
  for (const auto& p : hull)
    width = std::max(width, (p - hull.front()).norm());
  if (width <= tolerance) {
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (const auto& p : hull)
      mean += p;
    return (com - mean / static_cast<double>(hull.size())).norm() <= tolerance;
  }
  if (hull.size() < 3) return false;
  const double margin = 0.25 * tolerance;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d a = hull[i], e = hull[(i + 1) % hull.size()] - a, w = com - a;
    if ((e.x() * w.y() - e.y() * w.x()) / e.norm() < margin) return false;
  }
  return true;
}

}  // namespace graspscope
