// graspscope: engine/geometry/icp_registration.cpp
#include "engine/geometry/icp_registration.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "engine/geometry/kd_tree.h"

namespace graspscope {
namespace {

// The rigid motion of a small twist (rotation vector w, translation t).
Eigen::Matrix4d twist(const Eigen::Matrix<double, 6, 1>& x) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  const Eigen::Vector3d w = x.head<3>();
  const double angle = w.norm();
  if (angle > 0) m.topLeftCorner<3, 3>() = Eigen::AngleAxisd(angle, w / angle).matrix();
  m.topRightCorner<3, 1>() = x.tail<3>();
  return m;
}

}  // namespace

IcpResult registerPointToPlane(const std::vector<Eigen::Vector3f>& modelPoints,
                               const std::vector<Eigen::Vector3f>& modelNormals,
                               const IcpTarget& target, const Eigen::Matrix4d& initial,
                               const IcpOptions& o) {
  IcpResult r;
  r.pose = initial;
  if (modelPoints.empty() || target.points.empty()) return r;
  // Only the target near the model takes part: a tree over a crop is built in milliseconds.
  Eigen::AlignedBox3d box;
  for (const auto& p : modelPoints)
    box.extend((initial.topLeftCorner<3, 3>() * p.cast<double>() + initial.topRightCorner<3, 1>()));
  const double grow = 2.0 * o.startDistance;
  box.min().array() -= grow;
  box.max().array() += grow;
  std::vector<Eigen::Vector3f> points, normals;
  for (std::size_t i = 0; i < target.points.size(); ++i)
    if (target.normals[i].squaredNorm() > 0.5f && box.contains(target.points[i].cast<double>())) {
      points.push_back(target.points[i]);
      normals.push_back(target.normals[i]);
    }
  if (points.empty()) return r;
  const KdTree3 tree(points);

  std::vector<Eigen::Vector3f> posed(modelPoints.size());
  std::vector<int> visible;
  const auto match = [&](double limit, auto&& use) {
    const Eigen::Matrix3d rot = r.pose.topLeftCorner<3, 3>();
    const Eigen::Vector3d t = r.pose.topRightCorner<3, 1>();
    visible.clear();
    for (std::size_t i = 0; i < modelPoints.size(); ++i) {
      const Eigen::Vector3d p = rot * modelPoints[i].cast<double>() + t;
      const Eigen::Vector3d n = rot * modelNormals[i].cast<double>();
      if (n.dot(p) < 0) {  // faces the camera
        posed[visible.size()] = p.cast<float>();
        visible.push_back(static_cast<int>(i));
      }
    }
    const std::vector<Eigen::Vector3f> queries(posed.begin(),
                                               posed.begin() + static_cast<long>(visible.size()));
    const std::vector<int> nearest = tree.nearest(queries);
    for (std::size_t k = 0; k < visible.size(); ++k) {
      const Eigen::Vector3d p = queries[k].cast<double>();
      const Eigen::Vector3d q = points[static_cast<std::size_t>(nearest[k])].cast<double>();
      if ((p - q).norm() <= limit)
        use(p, q, normals[static_cast<std::size_t>(nearest[k])].cast<double>());
    }
  };

  const int shrink = std::max(1, o.maxIterations / 2);
  for (int it = 0; it < o.maxIterations; ++it) {
    const double a = std::min(1.0, double(it) / shrink);
    const double limit = o.startDistance + a * (o.finalDistance - o.startDistance);
    Eigen::Matrix<double, 6, 6> ata = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> atb = Eigen::Matrix<double, 6, 1>::Zero();
    std::size_t used = 0;
    // Turns are taken about the model's centre, not the camera's: a sphere (or a cylinder about
    // its axis) leaves a turn undetermined, and about the centre that turn moves nothing.
    const Eigen::Vector3d c = r.pose.topRightCorner<3, 1>();
    match(limit, [&](const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& n) {
      Eigen::Matrix<double, 6, 1> row;
      row.head<3>() = (p - c).cross(n);
      row.tail<3>() = n;
      const double residual = n.dot(p - q);
      ata += row * row.transpose();
      atb -= row * residual;
      ++used;
    });
    r.iterations = it + 1;
    if (used < 6) break;
    // A little damping keeps the undetermined turns at zero instead of wherever LDLT lands.
    ata.diagonal().array() += 1e-9 * ata.trace() + 1e-12;
    Eigen::Matrix<double, 6, 1> x = ata.ldlt().solve(atb);
    if (!x.allFinite()) break;
    // A step at most 3° and 5 mm: the linearisation holds only for small motions, and a long
    // jump lands the model on another object's points.
    const double turn = x.head<3>().norm(), move = x.tail<3>().norm();
    if (turn > 0.05) x.head<3>() *= 0.05 / turn;
    if (move > 0.005) x.tail<3>() *= 0.005 / move;
    Eigen::Matrix4d toCentre = Eigen::Matrix4d::Identity(), back = Eigen::Matrix4d::Identity();
    toCentre.topRightCorner<3, 1>() = -c;
    back.topRightCorner<3, 1>() = c;
    r.pose = back * twist(x) * toCentre * r.pose;
    if (x.norm() < o.convergence && a >= 1) break;
  }
  double sum = 0;
  r.matches = 0;
  match(o.finalDistance,
        [&](const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d&) {
          sum += (p - q).squaredNorm();
          ++r.matches;
        });
  r.visiblePoints = visible.size();
  r.fitness = visible.empty() ? 0 : double(r.matches) / double(visible.size());
  r.rmse = r.matches ? std::sqrt(sum / double(r.matches)) : 0;
  return r;
}

}  // namespace graspscope
