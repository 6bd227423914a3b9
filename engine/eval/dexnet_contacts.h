// graspscope: engine/eval/dexnet_contacts.h — the contact model of graspnetAPI's evaluator:
// dex-net's jaw march through a signed distance grid, its three-sample parabola, the plane-fit
// normal and the antipodal friction-cone test, with the float32 round trips that decide
// discrete outcomes (../shared/docs/dexnet-force-closure.md, §1–§8).
#pragma once

#include <Eigen/Core>
#include <array>
#include <memory>

#include "engine/geometry/sdf_grid.h"

namespace graspscope {

/// dex-net's Sdf3D over an SdfGrid: the grid/object transforms with their float32 casts, the
/// trilinear value with its clamp and corner order, the surface test and the surface normal.
class DexnetSdf {
 public:
  explicit DexnetSdf(std::shared_ptr<const SdfGrid> grid);

  const SdfGrid& grid() const { return *grid_; }
  /// fl(fl(s·f32(x)) + t) per coordinate, s = 1/res, t = −s·origin.
  Eigen::Vector3d objToGrid(const Eigen::Vector3d& x) const;
  /// fl(fl(res·f32(g)) + origin).
  Eigen::Vector3d gridToObj(const Eigen::Vector3d& g) const;
  /// The signed distance (metres) at continuous grid coordinates. Outside the grid the
  /// reference returns the distance to a random subset of surface voxels plus its value; this
  /// returns the distance to the grid box plus the value at the nearest point inside it, which
  /// is equally never on the surface of a padded grid (the reference's own choice depends on
  /// NumPy's global random state, so no port can match it bit for bit).
  double value(const Eigen::Vector3d& g) const;
  /// |value| < res·√2/2 (strict).
  bool onSurface(const Eigen::Vector3d& g, double& value) const;
  double surfaceThreshold() const { return threshold_; }
  /// surface_normal: the least-variance direction of the on-surface samples of the 27-point
  /// stencil of radius 1.5 cells, turned SDF-outward. False when the SVD fails.
  bool surfaceNormal(const Eigen::Vector3d& g, Eigen::Vector3d& normal) const;

 private:
  std::shared_ptr<const SdfGrid> grid_;
  double s_ = 0, threshold_ = 0;
  Eigen::Vector3d t_ = Eigen::Vector3d::Zero();
};

/// One jaw's contact (object frame).
struct DexnetContact {
  bool found = false;   ///< the march met the surface and the parabola was accepted
  bool normal = false;  ///< the contact has a normal (else the jaw fails all the same)
  Eigen::Vector3d point = Eigen::Vector3d::Constant(std::nan(""));
  Eigen::Vector3f surfaceNormal = Eigen::Vector3f::Constant(std::nanf(""));  ///< float32, unit
  int sample = -1;  ///< index of the line sample where the contact was accepted
};

/// Both jaws closed on the object, and what the antipodal test makes of them.
struct DexnetClosing {
  std::array<DexnetContact, 2> jaws;  ///< jaw 1 walks +axis from centre − w/2·axis, jaw 2 −axis
  bool contacts = false;              ///< both jaws found a contact with a normal
  bool coincident = false;            ///< p1 == p2 exactly: never force closure
  /// Friction-cone angles α_i = arccos(|n_i·(p_j − p_i)| / (‖n_i‖·‖p_j − p_i‖)) (rad); NaN
  /// when rounding puts the cosine above 1 (the reference then passes the test).
  double alpha1 = std::nan(""), alpha2 = std::nan("");
};

/// close_fingers (check_approach = False) of a grasp with `center`, unit `axis` (the jaw
/// axis) and opening `width`, all in the object frame as double. Throws graspscope::Error
/// for a NaN width (the reference raises ValueError there).
DexnetClosing dexnetCloseFingers(const DexnetSdf& sdf, const Eigen::Vector3d& center,
                                 const Eigen::Vector3d& axis, double width);

/// PointGraspMetrics3D.force_closure with use_abs_value at friction μ: both angles within
/// arctan μ (NaN passes), contacts found, not coincident.
bool dexnetForceClosure(const DexnetClosing& closing, double mu);

/// get_grasp_score: scans μ = 1.2, 1.0, …, 0.2 and returns the last μ that held before the first
/// failure (0.2 if all held), or −1 when μ = 1.2 already fails. `tested` (optional) receives
/// per μ in that order 1, 0, or −1 for untested.
double dexnetGraspScore(const DexnetClosing& closing, std::array<int, 6>* tested = nullptr);

}  // namespace graspscope
