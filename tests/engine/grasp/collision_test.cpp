// graspscope: tests/engine/grasp/collision_test.cpp — the model-free collision detector.
#include <gtest/gtest.h>

#include "engine/grasp/model_free_collision.h"
#include "io/dataset/input.h"
#include "io/formats/grasp_files.h"
#include "io/formats/npz.h"
#include "tests/support/test_paths.h"

namespace graspscope {
namespace {

const DetectorGripper& gripper() {
  return io::defaultGripperSpec().detector;
}

// A grasp at the origin, approaching along +x, fingers along y, width 0.06, depth 0.02.
Grasp canonical() {
  Grasp g;
  g.width = 0.06;
  g.depth = 0.02;
  g.height = 0.02;
  return g;
}

GraspCollision detectWith(const std::vector<Eigen::Vector3d>& pts, const Grasp& g = canonical()) {
  return ModelFreeCollisionDetector::fromVoxelPoints(pts, 0.01, gripper()).detect(g);
}

TEST(ModelFreeCollision, EachPartIsRecognised) {
  // Fingers span x ∈ (d − 0.06, d) = (−0.04, 0.02); left at y ∈ (−0.04, −0.03), right (0.03, 0.04).
  EXPECT_EQ(detectWith({{0.0, -0.035, 0}}).partPoints[0], 1);
  EXPECT_EQ(detectWith({{0.0, 0.035, 0}}).partPoints[1], 1);
  // Palm: x ∈ (−0.05, −0.04]; corridor x ∈ (−0.10, −0.05].
  EXPECT_EQ(detectWith({{-0.045, 0.0, 0}}).partPoints[2], 1);
  EXPECT_EQ(detectWith({{-0.08, 0.01, 0}}).partPoints[3], 1);
  // Between the fingers is not a collision but counts as inner.
  const auto inner = detectWith({{0.0, 0.0, 0}});
  EXPECT_EQ(inner.innerPoints, 1);
  EXPECT_FALSE(inner.collides);
  // Outside the height band nothing counts.
  EXPECT_EQ(detectWith({{0.0, -0.035, 0.011}}).partPoints[0], 0);
}

TEST(ModelFreeCollision, IouThresholdDecidesCollision) {
  // Gripper volume in voxels (voxel 1 cm): 2·(0.02·0.06·0.01) + 0.02·0.08·0.01 + 0.02·0.08·0.05
  // = (2.4e-5 + 1.6e-5 + 8e-5) / 1e-6 = 120 voxels; one point = 1/120 < 0.01, two points > 0.01.
  const auto one = detectWith({{0.0, -0.035, 0}});
  EXPECT_NEAR(one.iou, 1.0 / 120.0, 1e-9);
  EXPECT_FALSE(one.collides);
  const auto two = detectWith({{0.0, -0.035, 0}, {0.01, 0.035, 0}});
  EXPECT_TRUE(two.collides);
  EXPECT_EQ(two.worstPart(), GripperPart::LeftFinger);
}

TEST(ModelFreeCollision, EmptyGraspAndFarAwayGrasp) {
  const auto empty = detectWith({});
  EXPECT_TRUE(empty.empty);
  EXPECT_FALSE(empty.collides);
  Grasp far = canonical();
  far.translation = {5, 5, 5};
  std::vector<Eigen::Vector3d> plate;
  for (int i = -5; i <= 5; ++i)
    for (int j = -5; j <= 5; ++j)
      plate.emplace_back(0.0, 0.005 * i, 0.002 * j);
  const auto r = detectWith(plate, far);
  EXPECT_FALSE(r.collides);
  EXPECT_EQ(r.innerPoints, 0);
  // Inner volume 0.02·0.06·0.06 / 1e-6 = 72 voxels; a full plate between the fingers is not empty.
  const auto full = detectWith(plate);
  EXPECT_FALSE(full.empty);
  EXPECT_GT(full.innerPoints, 60);
}

TEST(ModelFreeCollision, RotationMovesTheGripper) {
  Grasp g = canonical();
  g.rotation << 0, -1, 0, 1, 0, 0, 0, 0, 1;  // approach along +y, closing along −x
  g.translation = {0.2, 0.1, 0};
  // Left finger local (0, −0.035, 0) → world t + R·q = (0.2 + 0.035, 0.1, 0).
  EXPECT_EQ(detectWith({{0.235, 0.1, 0}}, g).partPoints[0], 1);
  const auto pts = ModelFreeCollisionDetector::fromVoxelPoints({{0.235, 0.1, 0}}, 0.01, gripper())
                       .pointsInGripper(g);
  ASSERT_EQ(pts.size(), 1u);
  EXPECT_EQ(pts[0].part, 0);
}

TEST(ModelFreeCollision, VoxelDownSampleMatchesOpen3dOnTheRealFrame) {
  GRASPSCOPE_REQUIRE_REAL_FRAME();
  GRASPSCOPE_REQUIRE_FIXTURES();
  const io::NpzReader z((test::fixturesDir() / "collision_expected_1024.npz").string());
  const auto expected = z.read("voxel_points");
  const auto in = io::loadInput(test::realFrameDir().string(), {});
  std::vector<Eigen::Vector3d> scene;
  for (const auto& p : in.cloud.positions)
    scene.push_back(p.cast<double>());
  const auto voxels = voxelDownSample(scene, 0.01);
  ASSERT_EQ(voxels.size(), expected.shape[0]);
  // Compare as sets: sort both.
  auto sorted = [](std::vector<Eigen::Vector3d> v) {
    std::sort(v.begin(), v.end(), [](const auto& a, const auto& b) {
      return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
    });
    return v;
  };
  const auto e = expected.toDouble();
  std::vector<Eigen::Vector3d> want;
  for (std::size_t i = 0; i < expected.shape[0]; ++i)
    want.emplace_back(e[3 * i], e[3 * i + 1], e[3 * i + 2]);
  const auto a = sorted(voxels), b = sorted(want);
  double worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    worst = std::max(worst, (a[i] - b[i]).cwiseAbs().maxCoeff());
  EXPECT_LT(worst, 1e-9);
}

TEST(ModelFreeCollision, ReproducesGraspnetBaselineOnTheRealFrame) {
  GRASPSCOPE_REQUIRE_FIXTURES();
  const io::NpzReader z((test::fixturesDir() / "collision_expected_1024.npz").string());
  const auto v = z.read("voxel_points").toDouble();
  std::vector<Eigen::Vector3d> voxels;
  for (std::size_t i = 0; i + 2 < v.size(); i += 3)
    voxels.emplace_back(v[i], v[i + 1], v[i + 2]);
  const GraspGroup grasps =
      io::readGraspGroup((test::fixturesDir() / "collision_grasps_1024.npy").string());
  const auto collision = z.read("collision").toInt64(), empty = z.read("empty").toInt64();
  const auto det = ModelFreeCollisionDetector::fromVoxelPoints(voxels, 0.01, gripper());
  const auto result = det.detect(grasps, {0.05, 0.01, 0.01});
  ASSERT_EQ(result.size(), 1024u);
  int collisionMismatch = 0, emptyMismatch = 0;
  for (std::size_t i = 0; i < result.size(); ++i) {
    collisionMismatch += result[i].collides != (collision[i] != 0);
    emptyMismatch += result[i].empty != (empty[i] != 0);
  }
  EXPECT_EQ(collisionMismatch, 0);
  EXPECT_EQ(emptyMismatch, 0);

  // End to end: our own voxel down-sampling of the 513,688 frame points gives the same verdicts.
  if (!test::haveRealFrame()) return;
  const auto in = io::loadInput(test::realFrameDir().string(), {});
  std::vector<Eigen::Vector3d> scene;
  for (const auto& p : in.cloud.positions)
    scene.push_back(p.cast<double>());
  const ModelFreeCollisionDetector full(scene, 0.01, gripper());
  const auto again = full.detect(grasps, {0.05, 0.01, 0.01});
  for (std::size_t i = 0; i < again.size(); ++i) {
    EXPECT_EQ(again[i].collides, collision[i] != 0) << i;
    EXPECT_EQ(again[i].empty, empty[i] != 0) << i;
  }
}

}  // namespace
}  // namespace graspscope
