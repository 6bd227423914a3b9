// graspscope: engine/eval/force_closure.cpp
#include "engine/eval/force_closure.h"

#include <algorithm>
#include <cmath>

#include "engine/eval/grasp_evaluation.h"

namespace graspscope {

JawContacts closeJaws(const RayCaster& mesh, const Eigen::Vector3d& center,
                      const Eigen::Vector3d& axis, double width) {
  JawContacts c;
  const double half = 0.5 * width;
  // A jaw of zero travel (width 0) starts at the centre: a contact only when the centre is on
  // the surface, which a ray cannot tell; dex-net's march samples the same single point.
  const float reach = static_cast<float>(half) + 1e-6f;
  const auto jaw = [&](const Eigen::Vector3d& start, const Eigen::Vector3d& dir, bool& have,
                       Eigen::Vector3d& p, Eigen::Vector3d& n) {
    const RayHit h = mesh.cast(start.cast<float>(), dir.cast<float>(), 0.f, reach);
    if (!h.hit) return;
    have = true;
    p = start + static_cast<double>(h.t) * dir;
    n = h.faceNormal.cast<double>();
  };
  jaw(center - half * axis, axis, c.have1, c.p1, c.n1);
  jaw(center + half * axis, -axis, c.have2, c.p2, c.n2);
  c.found = (c.have1 ? 1 : 0) + (c.have2 ? 1 : 0);
  return c;
}

bool frictionConeAngles(const JawContacts& c, double& alpha1, double& alpha2) {
  if (!c.have1 || !c.have2) return false;
  const Eigen::Vector3d d = c.p2 - c.p1;
  const double len = d.norm();
  if (!(len > 0) || !(c.n1.norm() > 0) || !(c.n2.norm() > 0)) return false;
  // |cos| makes the test blind to which way the normals point, as dex-net's use_abs_value.
  const auto angle = [&](const Eigen::Vector3d& n) {
    return std::acos(std::clamp(std::abs(n.dot(d)) / (n.norm() * len), 0.0, 1.0));
  };
  alpha1 = angle(c.n1);
  alpha2 = angle(c.n2);
  return true;
}

double graspScore(double alpha1, double alpha2) {
  double score = -1;
  for (auto it = kEvalFrictions.rbegin(); it != kEvalFrictions.rend(); ++it) {
    if (!forceClosure(alpha1, alpha2, *it)) break;
    score = *it;
  }
  return score;
}

}  // namespace graspscope
