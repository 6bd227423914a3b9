// graspscope: engine/geometry/sdf_builder.cpp
#include "engine/geometry/sdf_builder.h"

#include <embree3/rtcore.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "engine/core/error.h"
#include "engine/core/parallel.h"
#include "engine/core/progress.h"
#include "engine/core/random.h"

namespace graspscope {
namespace {

// Values are rounded to 0.1 µm, so that their shortest exact text has at most 7 decimals
// (about 10 bytes a line instead of 21) and a file round-trips exactly. 0.1 µm is 50× below the
// 1 % jitter of even a 0.5 mm cell, so no contact or normal notices it.
double quantise(double v) {
  return std::round(v * 1e7) / 1e7;
}

using Triangle = std::array<Eigen::Vector3d, 3>;
constexpr double kInf = std::numeric_limits<double>::infinity();

double segmentDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                       const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

// The triangle is convex, so its point nearest to p is the nearest point to p's projection q
// onto the triangle's plane: q itself when it falls inside, else a point on an edge whose line
// q lies beyond (the only edges that can hold it, so at most two are measured).
double triangleDistance(const Eigen::Vector3d& p, const Triangle& t) {
  const Eigen::Vector3d n = (t[1] - t[0]).cross(t[2] - t[0]);
  const double nn = n.squaredNorm();
  if (!(nn > 0))  // degenerate: a segment or a point
    return std::min({segmentDistance(p, t[0], t[1]), segmentDistance(p, t[1], t[2]),
                     segmentDistance(p, t[2], t[0])});
  const double h = (p - t[0]).dot(n);
  const Eigen::Vector3d q = p - n * (h / nn);
  const bool outA = (t[1] - q).cross(t[2] - q).dot(n) < 0;  // beyond edge 1–2
  const bool outB = (t[2] - q).cross(t[0] - q).dot(n) < 0;  // beyond edge 2–0
  const bool outC = (t[0] - q).cross(t[1] - q).dot(n) < 0;  // beyond edge 0–1
  if (!outA && !outB && !outC) return std::fabs(h) / std::sqrt(nn);
  double d = kInf;
  if (outA) d = std::min(d, segmentDistance(p, t[1], t[2]));
  if (outB) d = std::min(d, segmentDistance(p, t[2], t[0]));
  if (outC) d = std::min(d, segmentDistance(p, t[0], t[1]));
  return d;
}

// Exact unsigned distance to a triangle set through Embree's BVH point queries. Each query
// starts from a known upper bound: the distance to the triangle nearest to the previous sample
// of the row, usually within a hair of the answer, so the query sphere only reaches the
// triangles that could still be closer. (The looser bound of the neighbour's distance plus the
// step, by the triangle inequality, reached ~200 triangles per far sample of a finely
// tessellated sphere.)
class DistanceQuery {
 public:
  explicit DistanceQuery(const std::vector<Triangle>& triangles) : triangles_(triangles) {
    for (const auto& t : triangles) {
      const Eigen::Vector3d c = (t[0] + t[1] + t[2]) / 3;
      bounds_.push_back({c, std::max({(t[0] - c).norm(), (t[1] - c).norm(), (t[2] - c).norm()})});
    }
    device_ = rtcNewDevice("threads=1");
    if (!device_) throw Error("Embree: cannot create a device for distance queries");
    scene_ = rtcNewScene(device_);
    rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
    RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 3 * triangles.size()));
    auto* ix = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), triangles.size()));
    for (std::size_t t = 0; t < triangles.size(); ++t)
      for (int c = 0; c < 3; ++c) {
        for (int a = 0; a < 3; ++a)
          v[9 * t + 3 * c + a] = static_cast<float>(triangles[t][c][a]);
        ix[3 * t + c] = static_cast<unsigned>(3 * t + c);
      }
    rtcCommitGeometry(g);
    rtcAttachGeometry(scene_, g);
    rtcReleaseGeometry(g);
    rtcCommitScene(scene_);
  }
  ~DistanceQuery() {
    rtcReleaseScene(scene_);
    rtcReleaseDevice(device_);
  }
  DistanceQuery(const DistanceQuery&) = delete;
  DistanceQuery& operator=(const DistanceQuery&) = delete;

  /// The distance from p to the nearest triangle. `hint` is a triangle likely to be near (the
  /// previous sample's nearest), or −1; on return it is p's nearest triangle.
  double operator()(const Eigen::Vector3d& p, int& hint) const {
    State s{this, p, kInf, -1};
    if (hint >= 0) {
      s.best = triangleDistance(p, triangles_[static_cast<std::size_t>(hint)]);
      s.nearest = hint;
    }
    run(s);
    hint = s.nearest;
    return s.best;
  }

 private:
  struct State {
    const DistanceQuery* self;
    Eigen::Vector3d p;
    double best;
    int nearest;
  };
  // The query point and radius are float in Embree; the slack covers their rounding, so the
  // culling never drops the nearest triangle. Distances themselves are computed in double.
  static float radiusOf(double d) {
    return d == kInf ? std::numeric_limits<float>::infinity()
                     : static_cast<float>(d * (1 + 1e-5) + 1e-7);
  }
  static bool visit(RTCPointQueryFunctionArguments* args) {
    auto* s = static_cast<State*>(args->userPtr);
    // Embree's boxes are loose around small slanted triangles; a bounding sphere rejects most
    // of what they let through before the exact (costly) distance.
    const Sphere& b = s->self->bounds_[args->primID];
    const double lower = (s->p - b.centre).norm() - b.radius;
    if (!(lower < s->best)) return false;
    const double d = triangleDistance(s->p, s->self->triangles_[args->primID]);
    if (!(d < s->best)) return false;
    s->best = d;
    s->nearest = static_cast<int>(args->primID);
    args->query->radius = radiusOf(d);
    return true;
  }
  void run(State& s) const {
    RTCPointQuery q;
    q.x = static_cast<float>(s.p.x());
    q.y = static_cast<float>(s.p.y());
    q.z = static_cast<float>(s.p.z());
    q.time = 0.f;
    q.radius = radiusOf(s.best);
    RTCPointQueryContext context;
    rtcInitPointQueryContext(&context);
    rtcPointQuery(scene_, &q, &context, &DistanceQuery::visit, &s);
  }

  struct Sphere {
    Eigen::Vector3d centre;
    double radius;
  };
  const std::vector<Triangle>& triangles_;
  std::vector<Sphere> bounds_;
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
};

// Which side of the line a→b the point p lies on in the (y, z) plane: +1 left, −1 right. The
// value is computed from the edge's endpoints in one canonical order, so the two triangles that
// share an edge always see exactly opposite values. An exact zero (p on the line: a box whose
// edges lie on grid rows) is decided as if p were moved by (ε, ε²), simulation of simplicity,
// so every row crosses a closed surface a consistent number of times, never twice or not at all
// at a shared edge or vertex.
int side(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p,
         double& value) {
  const bool swap = b.x() < a.x() || (b.x() == a.x() && b.y() < a.y());
  const Eigen::Vector2d& u = swap ? b : a;
  const Eigen::Vector2d& w = swap ? a : b;
  const double v = (w.x() - u.x()) * (p.y() - u.y()) - (w.y() - u.y()) * (p.x() - u.x());
  int s = v > 0 ? 1 : v < 0 ? -1 : (w.y() != u.y() ? (w.y() > u.y() ? -1 : 1) : 1);
  value = swap ? -v : v;
  return swap ? -s : s;
}

// The signed crossings (+1 leaving the solid, −1 entering) of the +x ray through (y, z) with
// triangle t, appended to `out` as (x, sign).
void crossRow(const Triangle& t, const Eigen::Vector2d& p,
              std::vector<std::pair<double, int>>& out) {
  const Eigen::Vector2d a(t[0].y(), t[0].z()), b(t[1].y(), t[1].z()), c(t[2].y(), t[2].z());
  // The x component of the outward normal (b − a) × (c − a): > 0 where a +x ray leaves.
  const double area = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
  if (area == 0) return;  // parallel to the ray: a perturbed ray never meets it
  const int orientation = area > 0 ? 1 : -1;
  double eab, ebc, eca;
  if (side(a, b, p, eab) != orientation || side(b, c, p, ebc) != orientation ||
      side(c, a, p, eca) != orientation)
    return;
  // Barycentric weights from the edge values (the weight of a vertex is the opposite edge's).
  const double sum = eab + ebc + eca;
  double x = sum != 0 ? (ebc * t[0].x() + eca * t[1].x() + eab * t[2].x()) / sum
                      : (t[0].x() + t[1].x() + t[2].x()) / 3;
  x = std::clamp(x, std::min({t[0].x(), t[1].x(), t[2].x()}),
                 std::max({t[0].x(), t[1].x(), t[2].x()}));
  out.emplace_back(x, orientation);
}

// Uniform in [−1, 1], a fixed function of the cell index.
double cellJitter(std::size_t index) {
  SplitMix64 r(0x5DF0A11CE5EEDull ^ (static_cast<std::uint64_t>(index) * 0x9E3779B97F4A7C15ull));
  return 2 * r.uniform() - 1;
}

}  // namespace

SdfGrid sdfLayout(const Mesh& mesh, const SdfBuildOptions& o) {
  if (o.padding < 0)
    throw Error("SDF padding must be >= 0 cells, got " + std::to_string(o.padding));
  if (o.dim < 2 * o.padding + 3 || o.dim > 1000)
    throw Error("SDF dim must be in " + std::to_string(2 * o.padding + 3) + "..1000 for padding " +
                std::to_string(o.padding) + ", got " + std::to_string(o.dim));
  if (!(o.perturbation >= 0 && o.perturbation < 0.5))
    throw Error("SDF perturbation must be in [0, 0.5) cells");
  if (mesh.triangles.empty()) throw Error("the mesh has no triangles: nothing to measure from");
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(kInf), hi = -lo;
  for (const auto& v : mesh.vertices) {
    if (!v.allFinite()) throw Error("the mesh has a vertex that is not finite");
    lo = lo.cwiseMin(v.cast<double>());
    hi = hi.cwiseMax(v.cast<double>());
  }
  const Eigen::Vector3d extent = hi - lo, centre = 0.5 * (lo + hi);
  int longest = 0;
  for (int a = 1; a < 3; ++a)
    if (extent[a] > extent[longest]) longest = a;
  if (!(extent[longest] > 0)) throw Error("the mesh's bounding box is a single point");
  SdfGrid g;
  g.resolution = extent[longest] / (o.dim - 2 * o.padding - 1);
  for (int a = 0; a < 3; ++a) {
    // The tolerance keeps an axis as long as the longest (a cube) at exactly dim samples.
    g.dims[a] = a == longest ? o.dim
                             : static_cast<int>(std::ceil(extent[a] / g.resolution - 1e-9)) + 1 +
                                   2 * o.padding;
    g.origin[a] = centre[a] - g.resolution * (g.dims[a] - 1) / 2;
  }
  return g;
}

SdfGrid buildSdf(const Mesh& mesh, const SdfBuildOptions& o) {
  SdfGrid g = sdfLayout(mesh, o);
  std::vector<Triangle> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    Triangle d;
    for (int c = 0; c < 3; ++c) {
      if (t[c] < 0 || static_cast<std::size_t>(t[c]) >= mesh.vertices.size())
        throw Error("the mesh has a triangle with a vertex index out of range");
      d[c] = mesh.vertices[static_cast<std::size_t>(t[c])].cast<double>();
    }
    triangles.push_back(d);
  }
  const int nx = g.dims.x(), ny = g.dims.y(), nz = g.dims.z();
  const double res = g.resolution;
  const auto cellOf = [&](double v, int a) { return (v - g.origin[a]) / res; };
  // Triangles by the z-slices whose rows they may cross (one cell of slack each side; the
  // exact test decides).
  std::vector<std::vector<int>> bySlice(static_cast<std::size_t>(nz));
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const auto& tr = triangles[t];
    const double z0 = std::min({tr[0].z(), tr[1].z(), tr[2].z()});
    const double z1 = std::max({tr[0].z(), tr[1].z(), tr[2].z()});
    const int k0 = std::max(0, static_cast<int>(std::floor(cellOf(z0, 2))));
    const int k1 = std::min(nz - 1, static_cast<int>(std::ceil(cellOf(z1, 2))));
    for (int k = k0; k <= k1; ++k)
      bySlice[static_cast<std::size_t>(k)].push_back(static_cast<int>(t));
  }
  const DistanceQuery distance(triangles);
  g.values.assign(g.size(), 0.0);

  const auto slice = [&](int k) {
    const double z = g.origin.z() + res * k;
    std::vector<std::vector<std::pair<double, int>>> rows(static_cast<std::size_t>(ny));
    for (int t : bySlice[static_cast<std::size_t>(k)]) {
      const auto& tr = triangles[static_cast<std::size_t>(t)];
      const double y0 = std::min({tr[0].y(), tr[1].y(), tr[2].y()});
      const double y1 = std::max({tr[0].y(), tr[1].y(), tr[2].y()});
      const int j0 = std::max(0, static_cast<int>(std::floor(cellOf(y0, 1))));
      const int j1 = std::min(ny - 1, static_cast<int>(std::ceil(cellOf(y1, 1))));
      for (int j = j0; j <= j1; ++j)
        crossRow(tr, {g.origin.y() + res * j, z}, rows[static_cast<std::size_t>(j)]);
    }
    int rowStart = -1;  // nearest triangle of (0, j − 1, k): the hint for the next row
    for (int j = 0; j < ny; ++j) {
      auto& crossings = rows[static_cast<std::size_t>(j)];
      std::sort(crossings.begin(), crossings.end());
      // Winding number at x_i: leaving minus entering crossings beyond x_i, swept from +x.
      int winding = 0;
      std::size_t next = crossings.size();
      for (int i = nx - 1; i >= 0; --i) {
        const double x = g.origin.x() + res * i;
        while (next > 0 && crossings[next - 1].first > x)
          winding += crossings[--next].second;
        g.values[g.index(i, j, k)] = winding >= 1 ? -1.0 : 1.0;
      }
      // Distances walk the row up in x, each query hinted by its neighbour's nearest triangle.
      int hint = rowStart;
      for (int i = 0; i < nx; ++i) {
        const Eigen::Vector3d p(g.origin.x() + res * i, g.origin.y() + res * j, z);
        const double d = distance(p, hint);
        if (i == 0) rowStart = hint;
        const std::size_t cell = g.index(i, j, k);
        g.values[cell] = quantise(g.values[cell] * d + o.perturbation * res * cellJitter(cell));
      }
    }
    if (o.progress) o.progress->advance();
  };
  // Slices are dealt out round-robin, so threads share the cheap and the costly ones alike;
  // every value depends only on its cell, so the result does not depend on the thread count.
  const std::size_t workers = std::min<std::size_t>(workerCount(), static_cast<std::size_t>(nz));
  parallelFor(
      workers,
      [&](std::size_t w0, std::size_t w1) {
        for (std::size_t w = w0; w < w1; ++w)
          for (std::size_t k = w; k < static_cast<std::size_t>(nz); k += workers)
            slice(static_cast<int>(k));
      },
      1);
  return g;
}

}  // namespace graspscope
