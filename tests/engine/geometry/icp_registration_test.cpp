// graspscope: tests/engine/geometry/icp_registration_test.cpp — point-to-plane ICP on rendered
// frames: every object of a synthetic scene, started 1 cm and 10° off its true pose, snaps back
// to within 2 mm and 1° (modulo the turn about its axis of symmetry, which no depth image can
// show; a sphere's turn not at all); a start with nothing nearby is left where it was, with fitness
// 0.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>

#include "engine/core/random.h"
#include "engine/frame/depth_normals.h"
#include "engine/geometry/icp_registration.h"
#include "engine/geometry/mesh_sampling.h"
#include "engine/synth/frame_renderer.h"
#include "engine/synth/object_library.h"
#include "engine/synth/scene_layout.h"

namespace graspscope {
namespace {

double degrees(const Eigen::Matrix3d& r) {
  return Eigen::AngleAxisd(r).angle() * 180 / M_PI;
}

// The axis (model frame) a kind of object looks the same about, or zero.
Eigen::Vector3d symmetryAxis(ShapeKind kind) {
  switch (kind) {
    case ShapeKind::Cylinder:
    case ShapeKind::Capsule:
    case ShapeKind::Cone:
    case ShapeKind::Torus:
    case ShapeKind::Bottle:
    case ShapeKind::Bowl:
    case ShapeKind::Disc:
      return Eigen::Vector3d::UnitZ();
    default:
      return Eigen::Vector3d::Zero();
  }
}

TEST(IcpRegistration, ObjectsStartedOneCentimetreAndTenDegreesOffSnapBack) {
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
  const IcpTarget target = depthTarget(f);
  SplitMix64 perturb(5);
  const auto uniform = [&] { return double(perturb.next() >> 11) / double(1ull << 53) * 2 - 1; };
  int checked = 0;
  for (std::size_t o = 0; o < scene.objects().size(); ++o) {
    const ObjectModel& m = scene.model(o);
    SCOPED_TRACE(m.name);
    const Eigen::Matrix4d truth = camToTable.inverse() * scene.objects()[o].objectToTable;
    std::vector<Eigen::Vector3f> pts, nrm;
    for (const auto& s : sampleSurfaceEven(m.mesh, 0.003f, 1)) {
      pts.push_back(s.point);
      nrm.push_back(s.normal);
    }
    Eigen::Vector3d axis(uniform(), uniform(), uniform()), shift(uniform(), uniform(), uniform());
    Eigen::Matrix4d off = Eigen::Matrix4d::Identity();
    off.topLeftCorner<3, 3>() = Eigen::AngleAxisd(10 * M_PI / 180, axis.normalized()).matrix();
    off.topRightCorner<3, 1>() = 0.01 * shift.normalized();
    // Turned about the object's centre, moved 1 cm: the start a user's drag leaves.
    const Eigen::Vector3d c = truth.topRightCorner<3, 1>();
    Eigen::Matrix4d start = truth;
    start.topLeftCorner<3, 3>() = off.topLeftCorner<3, 3>() * truth.topLeftCorner<3, 3>();
    start.topRightCorner<3, 1>() = c + off.topRightCorner<3, 1>();
    const IcpResult r = registerPointToPlane(pts, nrm, target, start);
    const Eigen::Matrix3d dr =
        r.pose.topLeftCorner<3, 3>() * truth.topLeftCorner<3, 3>().transpose();
    const double dt = (r.pose.topRightCorner<3, 1>() - truth.topRightCorner<3, 1>()).norm();
    const Eigen::Vector3d a = symmetryAxis(m.kind);
    // For a symmetric object, only the tilt of its axis is seen (and the shift along it).
    const double angle =
        m.kind == ShapeKind::Sphere ? 0  // every turn looks the same
        : a.isZero()                ? degrees(dr)
                                    : std::acos(std::clamp(
                                          (r.pose.topLeftCorner<3, 3>() * a).dot(truth.topLeftCorner<3, 3>() * a),
                                          -1.0, 1.0)) *
                           180 / M_PI;
    std::printf("%-14s fitness %.3f rmse %.2f mm, %d iterations: %.2f mm, %.2f deg\n",
                m.name.c_str(), r.fitness, r.rmse * 1000, r.iterations, dt * 1000, angle);
    if (r.visiblePoints < 200) continue;  // hidden under the others: nothing to fit
    ++checked;
    EXPECT_LT(dt, 0.002);
    EXPECT_LT(angle, 1.0);
    EXPECT_GT(r.fitness, 0.6);  // the rest is hidden behind other objects or seen edge-on
    EXPECT_LT(r.rmse, 0.0025);  // depth is whole millimetres
  }
  EXPECT_GE(checked, 6);
}

TEST(IcpRegistration, AStartWithNothingNearbyStaysWhereItWas) {
  RgbdFrame f;
  f.width = 64;
  f.height = 48;
  f.intrinsics = {60, 60, 32, 24, 64, 48};
  f.depth.assign(64 * 48, 500);  // a wall at 0.5 m
  const IcpTarget target = depthTarget(f);
  const std::vector<Eigen::Vector3f> pts = {{0, 0, 0}, {0.01f, 0, 0}},
                                     nrm = {{0, 0, -1}, {0, 0, -1}};
  Eigen::Matrix4d start = Eigen::Matrix4d::Identity();
  start(2, 3) = 2.0;  // 1.5 m behind the wall
  const IcpResult r = registerPointToPlane(pts, nrm, target, start);
  EXPECT_TRUE(r.pose.isApprox(start));
  EXPECT_EQ(r.fitness, 0);
  EXPECT_EQ(r.matches, 0u);
}

}  // namespace
}  // namespace graspscope
