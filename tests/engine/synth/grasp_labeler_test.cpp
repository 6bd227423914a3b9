// graspscope: tests/engine/synth/grasp_labeler_test.cpp — the look-ahead labels against physics
// that can be worked out by hand.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "engine/geometry/mesh_sampling.h"
#include "engine/geometry/sdf_builder.h"
#include "engine/synth/grasp_labeler.h"
#include "engine/synth/scene_collision.h"
#include "engine/synth/shapes.h"
#include "io/formats/grasp_files.h"

namespace graspscope {
namespace {

GraspLabelOptions options() {
  GraspLabelOptions o;
  o.gripper = io::defaultGripperSpec().evaluation;
  return o;
}

std::vector<Eigen::Vector3f> points(const Mesh& m, float spacing) {
  std::vector<Eigen::Vector3f> p;
  for (const auto& s : sampleSurfaceEven(m, spacing, 3))
    p.push_back(s.point);
  return p;
}

std::shared_ptr<const SdfGrid> sdfOf(const Mesh& m) {
  return std::make_shared<const SdfGrid>(buildSdf(m));
}

// The index of the view closest to a direction.
int viewToward(const GraspLabeler& l, const Eigen::Vector3f& dir) {
  int best = 0;
  for (int v = 0; v < kNumViews; ++v)
    if (l.views()[v].dot(dir) > l.views()[best].dot(dir)) best = v;
  return best;
}

TEST(GraspLabeler, SphereNeedsTheFrictionOfItsOffsetClosingLine) {
  // Closing line at distance δ from the centre of a sphere of radius R: the contact normals
  // are radial, at angle asin(δ/R) to the line, so μ = tan(asin(δ/R)); the label is the
  // lowest ladder rung at or above it.
  const float R = 0.035f;
  const Mesh sphere = makeSphere(R, {192, 96});
  const GraspLabeler l(sphere, sdfOf(sphere), points(sphere, 0.003f), options());
  for (double ratio : {0.0, 0.15, 0.33, 0.5, 0.62}) {
    const double delta = ratio * R;
    const GraspLabeler::Closing c =
        l.close(Eigen::Vector3f(0.f, 0.f, static_cast<float>(delta)), Eigen::Vector3f::UnitX());
    ASSERT_TRUE(c.contacts) << ratio;
    const double mu = std::tan(std::asin(ratio));
    EXPECT_NEAR(c.minFriction, mu, 0.01) << ratio;
    EXPECT_NEAR(c.distance, 2 * std::sqrt(R * R - delta * delta), 2e-4) << ratio;
    const float rung = l.gradeFriction(c.minFriction);
    EXPECT_NEAR(rung, std::max(0.1, std::ceil(mu * 10 - 1e-6) / 10), 1e-6)
        << "ratio " << ratio << " mu " << mu;
  }
  // δ/R = 0.8: μ = 1.33 exceeds the ladder.
  const auto far = l.close(Eigen::Vector3f(0, 0, 0.8f * R), Eigen::Vector3f::UnitX());
  EXPECT_EQ(l.gradeFriction(far.minFriction), -1.f);
}

TEST(GraspLabeler, BoxFacesGraspAtTheLowestRungAndEdgesFail) {
  const Mesh box = makeBox({0.06f, 0.04f, 0.05f});
  const GraspLabeler l(box, sdfOf(box), points(box, 0.003f), options());
  // Perpendicular to two parallel faces: antipodal, the lowest rung.
  const auto across = l.close({0.f, 0.f, 0.f}, Eigen::Vector3f::UnitX());
  ASSERT_TRUE(across.contacts);
  EXPECT_NEAR(across.distance, 0.06, 1e-5);
  EXPECT_NEAR(across.minFriction, 0.0, 1e-5);
  EXPECT_EQ(l.gradeFriction(across.minFriction), 0.1f);
  // Across a vertical edge: the closing line cuts off the corner (x, y) = (0.03, 0.02), meeting
  // the faces x = 0.03 and y = 0.02. Along (1, −1) both normals are 45° off the line (μ = 1,
  // the top rung at best); along (2, −1) the y face is 63.4° off (μ = 2): no rung holds it.
  const Eigen::Vector3f nearCorner(0.0275f, 0.0175f, 0.f);
  const auto edge = l.close(nearCorner, Eigen::Vector3f(1, -1, 0).normalized());
  ASSERT_TRUE(edge.contacts);
  EXPECT_NEAR(edge.minFriction, 1.0, 1e-4);
  const auto steep = l.close(nearCorner, Eigen::Vector3f(2, -1, 0).normalized());
  ASSERT_TRUE(steep.contacts);
  EXPECT_NEAR(steep.minFriction, 2.0, 1e-3);
  EXPECT_EQ(l.gradeFriction(steep.minFriction), -1.f);
}

// A cube turned so that one of the 300 views is exactly its top face normal and angle bin 0
// closes along one of its edges: the grasp from that view is then known by hand.
struct AlignedCube {
  Mesh mesh;
  int view = 299;
  Eigen::Vector3f top;  ///< centre of the top face
};

AlignedCube alignedCube(float size, const GraspLabeler& probe) {
  AlignedCube c;
  const Eigen::Vector3f view = probe.views()[c.view];
  const Eigen::Matrix3f g =
      viewpointToMatrix(-view.cast<double>(), 0.0);  // gripper axes at angle 0
  Eigen::Matrix3f r;  // cube x → closing axis, cube z → the view (−approach), y completes
  r.col(0) = g.col(1);
  r.col(2) = -g.col(0);
  r.col(1) = r.col(2).cross(r.col(0));
  c.mesh = makeBox({size, size, size});
  c.mesh.transform(r, Eigen::Vector3f::Zero());
  c.top = r * Eigen::Vector3f(0, 0, size / 2);
  return c;
}

TEST(GraspLabeler, TopFaceGraspFromAboveIsFreeAndFromBelowCollides) {
  const Mesh unit = makeBox({0.05f, 0.05f, 0.05f});
  const GraspLabeler probe(unit, sdfOf(unit), {}, options());
  const AlignedCube cube = alignedCube(0.05f, probe);
  const GraspLabeler l(cube.mesh, sdfOf(cube.mesh), points(cube.mesh, 0.003f), options());
  std::vector<float> scores(kGraspsPerPoint), offsets(3 * kGraspsPerPoint);
  std::vector<std::uint8_t> collision(kGraspsPerPoint);
  l.label(cube.top, {scores.data(), offsets.data(), collision.data()});
  const int down = viewToward(l, -l.views()[cube.view]);
  for (int d = 0; d < kNumDepths; ++d) {
    // From above, closing along an edge direction: antipodal faces, lowest rung, no collision.
    const int i = graspIndex(cube.view, 0, d);
    EXPECT_EQ(collision[i], 0) << "depth " << d;
    EXPECT_FLOAT_EQ(scores[i], 0.1f) << "depth " << d;
    EXPECT_FLOAT_EQ(offsets[3 * i], 0.f);
    EXPECT_FLOAT_EQ(offsets[3 * i + 1], static_cast<float>(depthOfBin(d)));
    EXPECT_NEAR(offsets[3 * i + 2], 0.05 + 0.01, 1e-5);  // contact distance + margin
    // Angle bin 6 closes along the other edge: the same.
    EXPECT_FLOAT_EQ(scores[graspIndex(cube.view, 6, d)], 0.1f);
    for (int a = 0; a < kNumAngles; ++a) {
      EXPECT_EQ(collision[graspIndex(down, a, d)], 1)
          << "approaching from inside the cube must collide";
      EXPECT_EQ(scores[graspIndex(down, a, d)], -1.f);
    }
  }
}

TEST(SceneCollision, GraspsApproachingFromBelowTheTableCollide) {
  const Mesh box = makeBox({0.05f, 0.05f, 0.05f});
  const GraspLabeler l(box, sdfOf(box), points(box, 0.003f), options());
  std::vector<float> scores(kGraspsPerPoint), offsets(3 * kGraspsPerPoint);
  std::vector<std::uint8_t> self(kGraspsPerPoint), scene(kGraspsPerPoint);
  // The box stands on the table: its centre 2.5 cm above z = 0.
  Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
  pose(2, 3) = 0.025;
  const SceneCollisionLabeler sc({}, options().gripper, 0.1);
  const Eigen::Vector3f side(0.025f, 0.f, 0.f);  // middle of a side face
  l.label(side, {scores.data(), offsets.data(), self.data()});
  sc.label(0, pose, side, offsets.data(), self.data(), scene.data());
  const int horizontal = viewToward(l, Eigen::Vector3f::UnitX());
  const int fromBelow = viewToward(l, Eigen::Vector3f(1, 0, -1.2f).normalized());
  int freeHorizontal = 0;
  for (int a = 0; a < kNumAngles; ++a)
    for (int d = 0; d < kNumDepths; ++d) {
      EXPECT_EQ(scene[graspIndex(fromBelow, a, d)], 1)
          << "a gripper coming up from under the table";
      freeHorizontal += scene[graspIndex(horizontal, a, d)] == 0;
      EXPECT_LE(self[graspIndex(horizontal, a, d)],
                scene[graspIndex(horizontal, a, d)]);  // self ⊂ scene
    }
  // Horizontal grasps at mid-height: fingers 2.5 cm above the table clear it when closing
  // horizontally, collide when closing vertically (a finger would go into the table).
  EXPECT_GT(freeHorizontal, 0);
  EXPECT_LT(freeHorizontal, kNumAngles * kNumDepths);
  // Another object right next to the face blocks those grasps.
  std::vector<Eigen::Vector3f> wall;
  for (float y = -0.1f; y <= 0.1f; y += 0.003f)
    for (float z = 0.f; z <= 0.1f; z += 0.003f)
      wall.emplace_back(0.055f, y, z);
  const SceneCollisionLabeler blocked({{}, wall}, options().gripper, 0.1);
  blocked.label(0, pose, side, offsets.data(), self.data(), scene.data());
  for (int a = 0; a < kNumAngles; ++a)
    for (int d = 0; d < kNumDepths; ++d)
      EXPECT_EQ(scene[graspIndex(horizontal, a, d)], 1);
}

}  // namespace
}  // namespace graspscope
