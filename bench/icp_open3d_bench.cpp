// graspscope: bench/icp_open3d_bench.cpp — annotate-scene's snap against Open3D's
// RegistrationICP (TransformationEstimationPointToPlane), side by side on the same inputs: a
// rendered Kinect frame (1280x720) of 8 objects, each started 1 cm and 10° off its true pose
// from several directions. Both get the model's surface (3 mm) and the frame's points with the
// same normals; Open3D gets them cropped to the object as ours crops them, the visible side of
// the model at the start, and two stages (2 cm, then 6 mm, 20 iterations each) like our
// schedule. Prints the median time and the median error of each.
//   bench_icp_open3d [STARTS_PER_OBJECT]
#include <open3d/geometry/PointCloud.h>
#include <open3d/pipelines/registration/Registration.h>
#include <open3d/pipelines/registration/TransformationEstimation.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "engine/core/random.h"
#include "engine/frame/depth_normals.h"
#include "engine/geometry/icp_registration.h"
#include "engine/geometry/mesh_sampling.h"
#include "engine/synth/frame_renderer.h"
#include "engine/synth/object_library.h"
#include "engine/synth/scene_layout.h"

using namespace graspscope;

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

bool axisSymmetric(ShapeKind k) {
  // HexPrism: a sixth of a turn about its axis looks the same, so only the axis is compared.
  return k == ShapeKind::Cylinder || k == ShapeKind::Capsule || k == ShapeKind::Cone ||
         k == ShapeKind::Torus || k == ShapeKind::Bottle || k == ShapeKind::Bowl ||
         k == ShapeKind::Disc || k == ShapeKind::HexPrism;
}

// Millimetres and degrees from the truth (a symmetric object's turn about its axis not counted).
std::pair<double, double> errors(const Eigen::Matrix4d& got, const Eigen::Matrix4d& truth,
                                 ShapeKind kind) {
  const double mm = (got.topRightCorner<3, 1>() - truth.topRightCorner<3, 1>()).norm() * 1000;
  double deg = 0;
  if (kind == ShapeKind::Sphere) {
  } else if (axisSymmetric(kind)) {
    const Eigen::Vector3d a = got.block<3, 1>(0, 2), b = truth.block<3, 1>(0, 2);
    deg = std::acos(std::clamp(a.dot(b), -1.0, 1.0)) * 180 / M_PI;
  } else {
    deg = Eigen::AngleAxisd(
              Eigen::Matrix3d(got.topLeftCorner<3, 3>() * truth.topLeftCorner<3, 3>().transpose()))
              .angle() *
          180 / M_PI;
  }
  return {mm, deg};
}

}  // namespace

int main(int argc, char** argv) {
  const int starts = argc > 1 ? std::atoi(argv[1]) : 5;
  const auto library = makeObjectLibrary(16, 4);
  SplitMix64 rng(21);
  LayoutOptions lo;
  lo.minObjects = lo.maxObjects = 8;
  const SyntheticScene scene(library, layoutScene(library, lo, rng));
  const PinholeIntrinsics k = kinectIntrinsics();
  const Eigen::Matrix4d camToTable = hemisphereTrajectory(1, {}).front();
  const RenderedFrame rendered = renderFrame(scene, k, camToTable);
  RgbdFrame f;
  f.width = rendered.width;
  f.height = rendered.height;
  f.depth = rendered.depthMm;
  f.intrinsics = k;
  const auto t0 = std::chrono::steady_clock::now();
  const IcpTarget target = depthTarget(f);
  std::printf(
      "frame 1280x720: %zu points, normals in %.1f ms\n", target.points.size(),
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  std::vector<double> oursMs, o3dMs, oursMm, o3dMm, oursDeg, o3dDeg;
  SplitMix64 perturb(5);
  const auto uniform = [&] { return double(perturb.next() >> 11) / double(1ull << 53) * 2 - 1; };
  for (std::size_t o = 0; o < scene.objects().size(); ++o) {
    const ObjectModel& m = scene.model(o);
    const Eigen::Matrix4d truth = camToTable.inverse() * scene.objects()[o].objectToTable;
    std::vector<Eigen::Vector3f> pts, nrm;
    for (const auto& s : sampleSurfaceEven(m.mesh, 0.003f, 1)) {
      pts.push_back(s.point);
      nrm.push_back(s.normal);
    }
    for (int s = 0; s < starts; ++s) {
      const Eigen::Vector3d axis(uniform(), uniform(), uniform()), shift(uniform(), uniform(), 0);
      Eigen::Matrix4d start = truth;
      start.topLeftCorner<3, 3>() = Eigen::AngleAxisd(10 * M_PI / 180, axis.normalized()).matrix() *
                                    truth.topLeftCorner<3, 3>();
      start.topRightCorner<3, 1>() += 0.01 * shift.normalized();
      // Ours.
      auto a = std::chrono::steady_clock::now();
      const IcpResult ours = registerPointToPlane(pts, nrm, target, start);
      oursMs.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - a).count());
      if (ours.visiblePoints < 200) continue;  // hidden: neither has anything to fit
      // Open3D: the same crop of the target, the model's side facing the camera at the start.
      a = std::chrono::steady_clock::now();
      Eigen::AlignedBox3d box;
      for (const auto& p : pts)
        box.extend(start.topLeftCorner<3, 3>() * p.cast<double>() + start.topRightCorner<3, 1>());
      box.min().array() -= 0.04;
      box.max().array() += 0.04;
      open3d::geometry::PointCloud source, cloud;
      for (std::size_t i = 0; i < pts.size(); ++i) {
        const Eigen::Vector3d p =
            start.topLeftCorner<3, 3>() * pts[i].cast<double>() + start.topRightCorner<3, 1>();
        const Eigen::Vector3d n = start.topLeftCorner<3, 3>() * nrm[i].cast<double>();
        if (n.dot(p) < 0) source.points_.push_back(pts[i].cast<double>());
      }
      for (std::size_t i = 0; i < target.points.size(); ++i)
        if (target.normals[i].squaredNorm() > 0.5f &&
            box.contains(target.points[i].cast<double>())) {
          cloud.points_.push_back(target.points[i].cast<double>());
          cloud.normals_.push_back(target.normals[i].cast<double>());
        }
      namespace reg = open3d::pipelines::registration;
      const reg::TransformationEstimationPointToPlane estimation;
      reg::RegistrationResult r = reg::RegistrationICP(source, cloud, 0.02, start, estimation,
                                                       reg::ICPConvergenceCriteria(1e-6, 1e-6, 20));
      r = reg::RegistrationICP(source, cloud, 0.006, r.transformation_, estimation,
                               reg::ICPConvergenceCriteria(1e-6, 1e-6, 20));
      o3dMs.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - a).count());
      const auto [om, od] = errors(ours.pose, truth, m.kind);
      const auto [pm, pd] = errors(r.transformation_, truth, m.kind);
      oursMm.push_back(om);
      oursDeg.push_back(od);
      o3dMm.push_back(pm);
      o3dDeg.push_back(pd);
      std::printf(
          "%-14s ours %.2f mm %.2f deg (fitness %.3f) | Open3D %.2f mm %.2f deg (fitness %.3f)\n",
          m.name.c_str(), om, od, ours.fitness, pm, pd, r.fitness_);
    }
  }
  const auto worst = [](std::vector<double> v) {
    return v.empty() ? 0 : *std::max_element(v.begin(), v.end());
  };
  const auto within = [](const std::vector<double>& mm, const std::vector<double>& deg) {
    int n = 0;
    for (std::size_t i = 0; i < mm.size(); ++i)
      n += mm[i] < 2 && deg[i] < 1 ? 1 : 0;
    return n;
  };
  std::printf(
      "\n%zu snaps. ours: %.1f ms median; %d within 2 mm and 1 deg; %.2f mm, %.2f deg "
      "median; worst %.2f mm, %.2f deg\n",
      oursMm.size(), median(oursMs), within(oursMm, oursDeg), median(oursMm), median(oursDeg),
      worst(oursMm), worst(oursDeg));
  std::printf(
      "Open3D RegistrationICP (point-to-plane, same crop, 2 stages): %.1f ms median; %d "
      "within 2 mm and 1 deg; %.2f mm, %.2f deg median; worst %.2f mm, %.2f deg\n",
      median(o3dMs), within(o3dMm, o3dDeg), median(o3dMm), median(o3dDeg), worst(o3dMm),
      worst(o3dDeg));
  return 0;
}
