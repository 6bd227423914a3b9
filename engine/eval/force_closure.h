// graspscope: engine/eval/force_closure.h — dex-net's two-finger force closure (reference
// §4.4) with contacts measured on the mesh instead of on a signed-distance grid.
#pragma once

#include <Eigen/Core>

#include "engine/geometry/ray_caster.h"

namespace graspscope {

/// Where the two jaws of a closing parallel gripper touch the object.
struct JawContacts {
  int found = 0;  ///< 2 when both jaws met the surface
  bool have1 = false, have2 = false;
  Eigen::Vector3d p1 = Eigen::Vector3d::Zero(), n1 = Eigen::Vector3d::Zero();
  Eigen::Vector3d p2 = Eigen::Vector3d::Zero(), n2 = Eigen::Vector3d::Zero();
};

/// dex-net's close_fingers without the approach check: each jaw starts at an end of the jaw
/// line, centre ∓ (width/2)·axis, and moves toward the centre; its contact is the first
/// surface it meets within width/2 (a ray cast on the mesh, both sides of every triangle).
/// The normal is the hit triangle's face normal. Object frame throughout; `axis` unit.
JawContacts closeJaws(const RayCaster& mesh, const Eigen::Vector3d& center,
                      const Eigen::Vector3d& axis, double width);

/// The friction-cone angles of the antipodal test: α_i = arccos(|n_i·(p_j − p_i)| /
/// (|n_i|·|p_j − p_i|)). False when a contact is missing or the two coincide.
bool frictionConeAngles(const JawContacts& c, double& alpha1, double& alpha2);

/// Force closure at friction μ: both angles within the cone, α_i ≤ arctan μ.
inline bool forceClosure(double alpha1, double alpha2, double mu);

/// graspnetAPI's get_grasp_score over μ = 1.2, 1.0, …, 0.2: the smallest μ that still closes,
/// stopping at the first failure after a success; −1 when even μ = 1.2 fails.
double graspScore(double alpha1, double alpha2);

}  // namespace graspscope

#include <cmath>

inline bool graspscope::forceClosure(double alpha1, double alpha2, double mu) {
  const double cone = std::atan(mu);
  return alpha1 <= cone && alpha2 <= cone;
}
