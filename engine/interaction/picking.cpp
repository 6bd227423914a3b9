// graspscope: engine/interaction/picking.cpp
#include "engine/interaction/picking.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <mutex>
#include <string>

#include "engine/core/error.h"
#include "engine/core/parallel.h"

namespace graspscope {
namespace {

// Below this many points one thread is faster than starting threads.
constexpr std::size_t kMinPointsPerThread = std::size_t{1} << 16;

void requireMaskSize(const std::vector<std::uint8_t>* mask, std::size_t n, const char* what) {
  if (mask && mask->size() != n)
    throw Error(std::string(what) + " mask has " + std::to_string(mask->size()) + " entries for " +
                std::to_string(n) + " items");
}

// World → camera → pixel in double, the exact reference every candidate is checked against.
struct Projector {
  explicit Projector(const ViewSpec& view)
      : worldToCam(worldToCamera(view)),
        k(effectiveIntrinsics(view)),
        zNear(view.zNear),
        zFar(view.zFar) {}

  Eigen::Vector3d camera(const Eigen::Vector3d& world) const {
    return worldToCam.block<3, 3>(0, 0) * world + worldToCam.block<3, 1>(0, 3);
  }
  Eigen::Vector2d pixel(const Eigen::Vector3d& cam) const {
    return {k.fx * cam.x() / cam.z() + k.cx, k.fy * cam.y() / cam.z() + k.cy};
  }
  bool inDepthRange(double z) const { return z >= zNear && z <= zFar; }

  Eigen::Matrix4d worldToCam;
  PinholeIntrinsics k;
  double zNear, zFar;
};

// A cheap float pre-test for "projects within radius of the pixel and lies in the depth range",
// without a division: with a = fx·x + (cx − u)·z and b = fy·y + (cy − v)·z, the point is inside
// when a² + b² ≤ (r·z)². Rows and limits are widened so that float rounding never rejects a
// point the exact double test accepts; candidates are then checked in double.
struct DiscFilter {
  DiscFilter(const Projector& p, const Eigen::Vector2d& pixel, double radiusPx) {
    const Eigen::Matrix4d& m = p.worldToCam;
    const Eigen::Vector4d rowA = p.k.fx * m.row(0) + (p.k.cx - pixel.x()) * m.row(2);
    const Eigen::Vector4d rowB = p.k.fy * m.row(1) + (p.k.cy - pixel.y()) * m.row(2);
    a = rowA.cast<float>();
    b = rowB.cast<float>();
    z = m.row(2).transpose().cast<float>();
    radius = static_cast<float>(radiusPx + 0.5 + 1e-3 * radiusPx);
    const double slack = 1e-4 * std::max(1.0, m.block<3, 1>(0, 3).norm());
    zMin = static_cast<float>(p.zNear - slack - 1e-5 * std::abs(p.zNear));
    zMax = static_cast<float>(p.zFar + slack + 1e-5 * std::abs(p.zFar));
  }

  bool operator()(const Eigen::Vector3f& q) const {
    const float x = q.x(), y = q.y(), w = q.z();
    const float zc = z[0] * x + z[1] * y + z[2] * w + z[3];
    const float ac = a[0] * x + a[1] * y + a[2] * w + a[3];
    const float bc = b[0] * x + b[1] * y + b[2] * w + b[3];
    const float rz = radius * zc;
    return (ac * ac + bc * bc <= rz * rz) & (zc >= zMin) & (zc <= zMax);
  }

  Eigen::Vector4f a, b, z;
  float radius, zMin, zMax;
};

// Calls onCandidate(i) for every point that passes the float pre-test and the mask.
template <class OnCandidate>
void scanDisc(const std::vector<Eigen::Vector3f>& points, const DiscFilter& filter,
              const std::vector<std::uint8_t>* visible, std::size_t begin, std::size_t end,
              OnCandidate&& onCandidate) {
  const Eigen::Vector3f* p = points.data();
  for (std::size_t i = begin; i < end; ++i)
    if (filter(p[i]) && (!visible || (*visible)[i])) onCandidate(i);
}

bool nearerToCursor(const PointPick& x, const PointPick& y) {
  if (x.pixelDistance != y.pixelDistance) return x.pixelDistance < y.pixelDistance;
  if (x.depth != y.depth) return x.depth < y.depth;
  return x.index < y.index;
}

// Möller–Trumbore, two-sided: the distance along the ray, or a negative value for a miss.
double intersect(const Ray& ray, const Eigen::Vector3d& v0, const Eigen::Vector3d& v1,
                 const Eigen::Vector3d& v2) {
  const Eigen::Vector3d e1 = v1 - v0, e2 = v2 - v0;
  const Eigen::Vector3d pv = ray.direction.cross(e2);
  const double det = e1.dot(pv);
  if (std::abs(det) < 1e-300) return -1;  // ray parallel to the triangle
  const double inv = 1.0 / det;
  const Eigen::Vector3d tv = ray.origin - v0;
  const double u = tv.dot(pv) * inv;
  if (u < 0 || u > 1) return -1;
  const Eigen::Vector3d qv = tv.cross(e1);
  const double v = ray.direction.dot(qv) * inv;
  if (v < 0 || u + v > 1) return -1;
  return e2.dot(qv) * inv;
}

}  // namespace

Ray rayThroughPixel(const ViewSpec& view, const Eigen::Vector2d& pixel) {
  const Projector p(view);
  const Eigen::Vector3d cam((pixel.x() - p.k.cx) / p.k.fx, (pixel.y() - p.k.cy) / p.k.fy, 1.0);
  // worldToCamera is rigid, so its rotation's transpose takes camera directions to the world.
  const Eigen::Vector3d dir = p.worldToCam.block<3, 3>(0, 0).transpose() * cam;
  return {view.eye, dir.normalized()};
}

std::optional<PointPick> pickPoint(const std::vector<Eigen::Vector3f>& points, const ViewSpec& view,
                                   const Eigen::Vector2d& pixel, double radiusPx,
                                   const std::vector<std::uint8_t>* visible) {
  // Visible = what the brush would paint: not hidden behind a nearer point in its own pixel
  // neighbourhood. Of those, the one nearest the cursor wins, so a click lands on the point
  // under it rather than on the nearest surface anywhere in the disc.
  const std::vector<std::size_t> seen = pointsInBrush(points, view, pixel, radiusPx, visible);
  const Projector proj(view);
  std::optional<PointPick> best;
  for (std::size_t i : seen) {
    const Eigen::Vector3d cam = proj.camera(points[i].cast<double>());
    const PointPick pick{i, (proj.pixel(cam) - pixel).norm(), cam.z()};
    if (!best || nearerToCursor(pick, *best)) best = pick;
  }
  return best;
}

std::vector<std::size_t> pointsInBrush(const std::vector<Eigen::Vector3f>& points,
                                       const ViewSpec& view, const Eigen::Vector2d& pixel,
                                       double radiusPx, const std::vector<std::uint8_t>* visible,
                                       double depthTolerance) {
  requireMaskSize(visible, points.size(), "visibility");
  struct Candidate {
    std::size_t index;
    int cell;  // pixel index in the image, row-major
    double depth;
    bool inBrush;
  };
  const Projector proj(view);
  // Points up to 1.5 px outside the brush take part in the occlusion test only, so a point on
  // the rim is still hidden by an occluder just outside it.
  const double gather = radiusPx + 1.5;
  const DiscFilter filter(proj, pixel, gather);
  std::vector<Candidate> candidates;
  std::mutex mutex;
  parallelFor(
      points.size(),
      [&](std::size_t begin, std::size_t end) {
        std::vector<Candidate> local;
        scanDisc(points, filter, visible, begin, end, [&](std::size_t i) {
          const Eigen::Vector3d cam = proj.camera(points[i].cast<double>());
          if (!proj.inDepthRange(cam.z()) || !(cam.z() > 0)) return;
          const Eigen::Vector2d px = proj.pixel(cam);
          const double d = (px - pixel).norm();
          if (!(d <= gather)) return;
          // Off-screen points are never drawn, so they are never painted.
          const long u = std::lround(px.x()), v = std::lround(px.y());
          if (u < 0 || v < 0 || u >= view.width || v >= view.height) return;
          local.push_back({i, static_cast<int>(v * view.width + u), cam.z(), d <= radiusPx});
        });
        std::lock_guard lock(mutex);
        candidates.insert(candidates.end(), local.begin(), local.end());
      },
      kMinPointsPerThread);
  std::sort(candidates.begin(), candidates.end(),
            [](const Candidate& x, const Candidate& y) { return x.index < y.index; });

  std::vector<std::size_t> out;
  if (!std::isfinite(depthTolerance)) {
    for (const Candidate& c : candidates)
      if (c.inBrush) out.push_back(c.index);
    return out;
  }
  // A depth buffer over the brush's pixels only: its size follows the brush, not the image.
  const int r = static_cast<int>(std::ceil(gather)) + 1;
  const int x0 = static_cast<int>(std::lround(pixel.x())) - r,
            y0 = static_cast<int>(std::lround(pixel.y())) - r, side = 2 * r + 1;
  std::vector<double> nearest(static_cast<std::size_t>(side) * side,
                              std::numeric_limits<double>::infinity());
  const auto slot = [&](int cell) -> std::optional<std::size_t> {
    const int x = cell % view.width - x0, y = cell / view.width - y0;
    if (x < 0 || y < 0 || x >= side || y >= side) return std::nullopt;
    return static_cast<std::size_t>(y) * side + x;
  };
  for (const Candidate& c : candidates)
    if (const auto s = slot(c.cell)) nearest[*s] = std::min(nearest[*s], c.depth);
  for (const Candidate& c : candidates) {
    if (!c.inBrush) continue;
    const int x = c.cell % view.width - x0, y = c.cell / view.width - y0;
    double front = c.depth;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if (x + dx >= 0 && y + dy >= 0 && x + dx < side && y + dy < side)
          front = std::min(front, nearest[static_cast<std::size_t>(y + dy) * side + (x + dx)]);
    if (c.depth <= front * (1.0 + depthTolerance)) out.push_back(c.index);
  }
  return out;
}

std::optional<std::size_t> pickGrasp(const GraspGroup& grasps, const ViewSpec& view,
                                     const Eigen::Vector2d& pixel, double radiusPx,
                                     const DrawingGripper& gripper,
                                     const std::vector<std::uint8_t>* shown) {
  requireMaskSize(shown, grasps.size(), "shown-grasp");
  const Projector proj(view);
  const Ray ray = rayThroughPixel(view, pixel);
  // Distance along the ray → camera depth, to clip hits like the renderer does.
  const double depthPerT = proj.worldToCam.block<1, 3>(2, 0).dot(ray.direction);

  std::optional<std::size_t> hit, near;
  double hitT = std::numeric_limits<double>::infinity();
  double nearPx = std::numeric_limits<double>::infinity();
  for (std::size_t g = 0; g < grasps.size(); ++g) {
    if (shown && !(*shown)[g]) continue;
    const TriangleMesh mesh = gripperMesh(grasps[g], gripper);
    for (const Eigen::Vector3i& tri : mesh.triangles) {
      const double t =
          intersect(ray, mesh.vertices[tri[0]], mesh.vertices[tri[1]], mesh.vertices[tri[2]]);
      if (t > 0 && t < hitT && proj.inDepthRange(t * depthPerT)) {
        hitT = t;
        hit = g;
      }
    }
    if (hit) continue;  // once something is hit the pixel fallback is not needed
    const auto consider = [&](const Eigen::Vector3d& world) {
      const Eigen::Vector3d cam = proj.camera(world);
      if (!proj.inDepthRange(cam.z()) || !(cam.z() > 0)) return;
      const double d = (proj.pixel(cam) - pixel).norm();
      if (d <= radiusPx && d < nearPx) {
        nearPx = d;
        near = g;
      }
    };
    consider(grasps[g].translation);
    for (const Eigen::Vector3d& v : mesh.vertices)
      consider(v);
  }
  return hit ? hit : near;
}

}  // namespace graspscope
