// graspscope: engine/gsnet/cylinder_query.h — GSNet's CloudCrop neighbourhoods: pointnet2's
// cylinder_query and the normalised, rotated grouped xyz (reference §6.4 CloudCrop).
#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

namespace graspscope::gsnet {

/// CylinderQueryAndGroup's settings (GSNet: radius 0.05, hmin −0.02, hmax 0.04, nsample 16).
struct CylinderParams {
  float radius = 0.05f;
  float hmin = -0.02f;
  float hmax = 0.04f;
  int nsample = 16;
};

/// For each centre c with rotation R (columns = gripper x, y, z in the camera frame), the
/// indices of the points p inside its cylinder: q = Rᵀ(p − c), inside iff
/// q_y² + q_z² < radius² and hmin < q_x < hmax (strict, float32 as the CUDA kernel). Like the
/// kernel, the first nsample hits in index order are taken (not the nearest); 1 ≤ hits <
/// nsample pads with the first hit; no hit leaves all nsample indices 0. A uniform grid
/// prefilters candidates, so the cost is ~ centres × (points near each centre).
/// Returns centres.size() × nsample indices, centre-major. GSNet queries the seeds themselves
/// (points = centres = the 1024 seeds). Throws graspscope::Error when the sizes differ or
/// nsample < 1.
std::vector<int> cylinderQuery(std::span<const Eigen::Vector3f> points,
                               std::span<const Eigen::Vector3f> centres,
                               std::span<const Eigen::Matrix3f> rotations,
                               const CylinderParams& params = {});

/// The grouped xyz GSNet feeds its SharedMLP (use_xyz, normalize_xyz, rotate_xyz): for centre
/// i and sample s, ((p − c)/radius) as a row vector times R, i.e. the point in the gripper frame
/// in units of the radius. `indices` is cylinderQuery's output. Returns centres × nsample
/// vectors, centre-major (the network's (B, 3, M, K) is this transposed).
std::vector<Eigen::Vector3f> groupedLocalXyz(std::span<const Eigen::Vector3f> points,
                                             std::span<const Eigen::Vector3f> centres,
                                             std::span<const Eigen::Matrix3f> rotations,
                                             std::span<const int> indices,
                                             const CylinderParams& params = {});

/// Whether q = Rᵀ(p − c) lies inside the cylinder, with the kernel's float32 expressions.
bool insideCylinder(const Eigen::Vector3f& p, const Eigen::Vector3f& centre,
                    const Eigen::Matrix3f& rotation, const CylinderParams& params = {});

}  // namespace graspscope::gsnet
