// graspscope: engine/eval/dexnet_contacts.cpp — written from the specification in
// ../shared/docs/dexnet-force-closure.md; section numbers below refer to it.
#include "engine/eval/dexnet_contacts.h"

#include <Eigen/SVD>
#include <algorithm>
#include <optional>
#include <vector>

#include "engine/core/error.h"

namespace graspscope {

DexnetSdf::DexnetSdf(std::shared_ptr<const SdfGrid> grid) : grid_(std::move(grid)) {
  if (!grid_ || grid_->size() == 0 || grid_->values.size() != grid_->size() ||
      !(grid_->resolution > 0))
    throw Error("an SDF needs a non-empty grid with a positive cell size");
  s_ = 1.0 / grid_->resolution;
  t_ = (-s_) * grid_->origin;  // autolab_core's inverse similarity: t = (−s)·origin
  threshold_ = grid_->resolution * std::sqrt(2.0) / 2;
}

// §1: each coordinate is cast to float32, the arithmetic is then double, without FMA.
Eigen::Vector3d DexnetSdf::objToGrid(const Eigen::Vector3d& x) const {
  Eigen::Vector3d g;
  for (int a = 0; a < 3; ++a)
    g[a] = s_ * static_cast<double>(static_cast<float>(x[a])) + t_[a];
  return g;
}

Eigen::Vector3d DexnetSdf::gridToObj(const Eigen::Vector3d& g) const {
  Eigen::Vector3d x;
  for (int a = 0; a < 3; ++a)
    x[a] = grid_->resolution * static_cast<double>(static_cast<float>(g[a])) + grid_->origin[a];
  return x;
}

namespace {

// Trilinear interpolation of §3 at a point already clamped into [0, dims − 1].
double trilinear(const SdfGrid& grid, const Eigen::Vector3d& cb) {
  static constexpr int kCorners[8][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1},
                                         {1, 1, 0}, {0, 1, 1}, {1, 0, 1}, {1, 1, 1}};
  const int f[3] = {static_cast<int>(std::floor(cb.x())), static_cast<int>(std::floor(cb.y())),
                    static_cast<int>(std::floor(cb.z()))};
  double sd = 0.0;
  for (const auto& c : kCorners) {
    const int p[3] = {f[0] + c[0], f[1] + c[1], f[2] + c[2]};
    double v = 0.0;
    if (p[0] >= 0 && p[1] >= 0 && p[2] >= 0 && p[0] < grid.dims.x() && p[1] < grid.dims.y() &&
        p[2] < grid.dims.z())
      v = grid.at(p[0], p[1], p[2]);
    const double w = ((1 - std::abs(p[0] - cb.x())) * (1 - std::abs(p[1] - cb.y()))) *
                     (1 - std::abs(p[2] - cb.z()));
    sd = sd + w * v;
  }
  return sd;
}

// Python's max(0, min(c, d − 1)): NaN becomes 0, and [d − 1, d) becomes d − 1.
double clampCoordinate(double c, int d) {
  const double hi = static_cast<double>(d - 1);
  const double m = hi < c ? hi : c;
  return m > 0 ? m : 0.0;
}

}  // namespace

double DexnetSdf::value(const Eigen::Vector3d& c) const {
  const SdfGrid& g = *grid_;
  Eigen::Vector3d cb;
  bool outside = false;
  for (int a = 0; a < 3; ++a) {
    outside = outside || c[a] < 0 || c[a] >= g.dims[a];  // NaN compares false: "inside"
    cb[a] = clampCoordinate(c[a], g.dims[a]);
  }
  const double inside = trilinear(g, cb);
  if (!outside) return inside;
  return (gridToObj(cb) - gridToObj(c)).norm() + inside;
}

bool DexnetSdf::onSurface(const Eigen::Vector3d& g, double& v) const {
  v = value(g);
  return std::abs(v) < threshold_;
}

bool DexnetSdf::surfaceNormal(const Eigen::Vector3d& g, Eigen::Vector3d& normal) const {
  // §6: the 27-point stencil in this nesting order, each off-centre offset scaled to 1.5 cells.
  constexpr double kDelta = 1.5;
  struct Sample {
    Eigen::Vector3d p;
    double v;
  };
  std::vector<Sample> x;
  x.reserve(27);
  const double steps[3] = {-kDelta, 0.0, kDelta};
  for (double dx : steps)
    for (double dy : steps)
      for (double dz : steps) {
        Eigen::Vector3d d(dx, dy, dz);
        const double n = std::sqrt((d.x() * d.x() + d.y() * d.y()) + d.z() * d.z());
        if (n != 0) d = (kDelta * d) / n;
        const Eigen::Vector3d c = g + d;
        const double v = value(c);
        if (std::abs(v) < threshold_) x.push_back({c, v});
      }
  if (x.empty()) return false;  // unreachable: callers test the centre first
  std::stable_sort(x.begin(), x.end(), [](const Sample& a, const Sample& b) { return a.v < b.v; });
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Sample& s : x)
    mean += s.p;
  mean /= static_cast<double>(x.size());
  Eigen::MatrixXd a(static_cast<Eigen::Index>(x.size()), 3);
  for (std::size_t i = 0; i < x.size(); ++i)
    a.row(static_cast<Eigen::Index>(i)) = (x[i].p - mean).transpose();
  Eigen::Vector3d n(0, 0, 1);  // LAPACK's U[:, 2] for a single sample (an all-zero A)
  if (x.size() > 1) {
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeFullV);
    if (svd.info() != Eigen::Success) return false;
    n = svd.matrixV().col(2);
  }
  if (value(g + 0.01 * n) < value(g)) n = -n;  // SDF-outward
  normal = n;
  return true;
}

namespace {

// 3×3 solve by LU with partial pivoting (LAPACK dgesv's algorithm); false when singular.
bool solve3(double a[3][3], double b[3], double w[3]) {
  int piv[3] = {0, 1, 2};
  for (int j = 0; j < 3; ++j) {
    int p = j;
    for (int i = j + 1; i < 3; ++i)
      if (std::abs(a[i][j]) > std::abs(a[p][j])) p = i;
    if (a[p][j] == 0) return false;
    if (p != j) {
      std::swap(a[p], a[j]);
      std::swap(piv[p], piv[j]);
    }
    const double r = 1.0 / a[j][j];
    for (int i = j + 1; i < 3; ++i) {
      a[i][j] *= r;
      for (int k = j + 1; k < 3; ++k)
        a[i][k] -= a[i][j] * a[j][k];
    }
  }
  double y[3] = {b[piv[0]], b[piv[1]], b[piv[2]]};
  for (int i = 1; i < 3; ++i)
    for (int k = 0; k < i; ++k)
      y[i] -= a[i][k] * y[k];
  for (int i = 2; i >= 0; --i) {
    for (int k = i + 1; k < 3; ++k)
      y[i] -= a[i][k] * w[k];
    w[i] = y[i] / a[i][i];
  }
  return true;
}

// numpy.roots of w0·t² + w1·t + w2 with w0 ≠ 0, larger magnitude first (LAPACK's order);
// complex roots are left out (the reference never accepts them).
std::vector<double> realRoots(const double w[3]) {
  if (w[2] == 0) {  // trailing zero: the linear factor's root, then 0.0
    if (w[1] == 0) return {0.0, 0.0};
    return {-w[1] / w[0], 0.0};
  }
  const double disc = w[1] * w[1] - 4 * w[0] * w[2];
  if (disc < 0) return {};
  const double q = -0.5 * (w[1] + std::copysign(std::sqrt(disc), w[1]));
  double r1 = q / w[0], r2 = q != 0 ? w[2] / q : r1;
  if (std::abs(r2) > std::abs(r1)) std::swap(r1, r2);
  return {r1, r2};
}

// §5 find_zero_crossing_quadratic with eps = 1 (grid units).
std::optional<Eigen::Vector3d> zeroCrossing(const Eigen::Vector3d& x1, double y1,
                                            const Eigen::Vector3d& x2, double y2,
                                            const Eigen::Vector3d& x3, double y3) {
  const Eigen::Vector3d d12 = x2 - x1;
  const Eigen::Vector3d v =
      d12 / std::sqrt((d12.x() * d12.x() + d12.y() * d12.y()) + d12.z() * d12.z());
  int k = 0;
  while (k < 2 && v[k] == 0)
    ++k;  // NaN != 0 stops here too
  const double t2 = d12[k] / v[k], t3 = (x3 - x1)[k] / v[k];
  double a[3][3] = {{0, 0, 1}, {t2 * t2, t2, 1}, {t3 * t3, t3, 1}};
  double b[3] = {y1, y2, y3}, w[3] = {0, 0, 0};
  if (!solve3(a, b, w)) return std::nullopt;
  if (std::abs(w[0]) < 1e-10) return std::nullopt;
  std::optional<double> t;
  for (double r : realRoots(w))
    if (r >= 0 && r <= 10) t = r;  // the last qualifying root wins
  if (!t) t = -w[1] / (2 * w[0]);
  if (*t < -1.0 || *t > 1.0) return std::nullopt;
  return Eigen::Vector3d(x1 + *t * v);
}

// §5 find_contact on one jaw line (grid coordinates).
DexnetContact findContact(const DexnetSdf& sdf, const std::vector<Eigen::Vector3d>& line) {
  DexnetContact c;
  const std::size_t n = line.size();
  bool found = false;
  double here = 0, before = 0, beforeBefore = 0;
  std::size_t i = 0;
  std::optional<Eigen::Vector3d> zc;
  for (; i < n && !found; ++i) {
    beforeBefore = before;
    before = here;
    const bool on = sdf.onSurface(line[i], here);
    if (!on) continue;
    found = true;
    if (i == 0) {
      const double next = sdf.value(line[1]);
      zc = zeroCrossing(line[0], here, line[1], next, line[2], sdf.value(line[2]));
      if (!zc || std::abs(next) < std::abs(here)) found = false;
    } else if (i == n - 1) {
      zc = zeroCrossing(line[i - 2], beforeBefore, line[i - 1], before, line[i], here);
      if (!zc) found = false;
    } else {
      const double next = sdf.value(line[i + 1]);
      zc = zeroCrossing(line[i - 1], before, line[i], here, line[i + 1], next);
      if (!zc || std::abs(next) < std::abs(here)) found = false;
    }
    if (found) c.sample = static_cast<int>(i);
  }
  if (!found) return c;
  c.found = true;
  c.point = sdf.gridToObj(*zc);
  // §6: Contact3D computes its normal on a second float32 round trip of the point.
  const Eigen::Vector3d travel = line[n - 1] - line[0];
  const Eigen::Vector3f inDir = (travel / travel.norm()).cast<float>();
  const Eigen::Vector3d g = sdf.objToGrid(c.point);
  double v = 0;
  Eigen::Vector3d normal;
  if (!sdf.onSurface(g, v) || !sdf.surfaceNormal(g, normal)) return c;
  if (inDir.cast<double>().dot(normal) > 0) normal = -normal;
  c.surfaceNormal = normal.cast<float>();
  c.normal = true;
  return c;
}

// The cone angle at a contact, with the reference's float32 norm of the normal.
double coneAngle(const Eigen::Vector3f& inward, const Eigen::Vector3d& diff) {
  const Eigen::Vector3d n = inward.cast<double>();
  const double dot = (n.x() * diff.x() + n.y() * diff.y()) + n.z() * diff.z();
  const float nn =
      std::sqrt((inward.x() * inward.x() + inward.y() * inward.y()) + inward.z() * inward.z());
  const double proj = std::abs(dot) / static_cast<double>(nn);
  const double len = std::sqrt((diff.x() * diff.x() + diff.y() * diff.y()) + diff.z() * diff.z());
  return std::acos(proj / len);  // NaN above 1, as numpy's arccos
}

}  // namespace

DexnetClosing dexnetCloseFingers(const DexnetSdf& sdf, const Eigen::Vector3d& center,
                                 const Eigen::Vector3d& axis, double width) {
  if (std::isnan(width))
    throw Error("a grasp width is NaN: dex-net's close_fingers cannot sample its jaw lines");
  // §4: n = max(trunc(s·w), 3) samples from each open end to the centre, numpy.linspace steps.
  const double gridWidth = width / sdf.grid().resolution;
  const double samples = std::trunc(2 * gridWidth / 2);
  const std::size_t n = static_cast<std::size_t>(std::max(samples, 3.0));
  const double half = width / 2 - 0.0 / 2;
  const double step = half / static_cast<double>(n - 1);
  std::vector<double> ts(n);
  for (std::size_t i = 0; i < n; ++i)
    ts[i] = step == 0 ? static_cast<double>(i) / static_cast<double>(n - 1) * half
                      : static_cast<double>(i) * step;
  ts[n - 1] = half;
  const Eigen::Vector3d g1 = center - (width / 2) * axis, g2 = center + (width / 2) * axis;
  const Eigen::Vector3d back = -axis;
  std::vector<Eigen::Vector3d> l1(n), l2(n);
  for (std::size_t i = 0; i < n; ++i) {
    l1[i] = sdf.objToGrid(g1 + ts[i] * axis);
    l2[i] = sdf.objToGrid(g2 + ts[i] * back);
  }
  DexnetClosing r;
  r.jaws[0] = findContact(sdf, l1);
  r.jaws[1] = findContact(sdf, l2);
  r.contacts = r.jaws[0].found && r.jaws[0].normal && r.jaws[1].found && r.jaws[1].normal;
  if (!r.contacts) return r;
  const Eigen::Vector3d& p1 = r.jaws[0].point;
  const Eigen::Vector3d& p2 = r.jaws[1].point;
  r.coincident = p1 == p2;
  if (r.coincident) return r;
  r.alpha1 = coneAngle(-r.jaws[0].surfaceNormal, p2 - p1);
  r.alpha2 = coneAngle(-r.jaws[1].surfaceNormal, p1 - p2);
  return r;
}

bool dexnetForceClosure(const DexnetClosing& c, double mu) {
  if (!c.contacts || c.coincident) return false;
  const double cone = std::atan(mu);
  return !(c.alpha1 > cone) && !(c.alpha2 > cone);  // NaN passes, as in the reference
}

double dexnetGraspScore(const DexnetClosing& c, std::array<int, 6>* tested) {
  static constexpr double kScan[6] = {1.2, 1.0, 0.8, 0.6, 0.4, 0.2};
  if (tested) tested->fill(-1);
  double quality = -1;
  bool current = false;
  for (int j = 0; j < 6; ++j) {
    const bool previous = current;
    current = dexnetForceClosure(c, kScan[j]);
    if (tested) (*tested)[static_cast<std::size_t>(j)] = current ? 1 : 0;
    if (previous && !current) {
      quality = kScan[j - 1];
      break;
    }
    if (current && j == 5) {
      quality = 0.2;
      break;
    }
    if (j == 0 && !current) break;
  }
  return quality;
}

}  // namespace graspscope
