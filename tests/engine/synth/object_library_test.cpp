// graspscope: tests/engine/synth/object_library_test.cpp
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <set>
#include <string>

#include "engine/core/error.h"
#include "engine/geometry/ray_caster.h"
#include "engine/synth/object_library.h"
#include "engine/synth/shapes.h"

namespace graspscope {
namespace {

constexpr float kPi = 3.14159265358979323846f;

Eigen::Matrix3f aboutX(float degrees) {
  return Eigen::AngleAxisf(degrees * kPi / 180, Eigen::Vector3f::UnitX()).toRotationMatrix();
}

void expectValidModel(const ObjectModel& m) {
  SCOPED_TRACE(m.name);
  EXPECT_TRUE(isWatertight(m.mesh));
  EXPECT_GT(m.mesh.volume(), 0);
  const Eigen::Vector3f extent = m.mesh.bounds().extent();
  EXPECT_GE(extent.maxCoeff(), 0.02f);
  EXPECT_LE(extent.maxCoeff(), 0.20f);
  EXPECT_GE(extent.minCoeff(), 0.02f);
  // Some axis fits between the fingers of a 0.1 m parallel gripper.
  EXPECT_LE(extent.minCoeff(), 0.10f);
  EXPECT_TRUE(m.mesh.bounds().center().isZero(1e-6f));
  EXPECT_TRUE((m.color.array() >= 0).all() && (m.color.array() <= 1).all());
  EXPECT_GT(m.color.maxCoeff() - m.color.minCoeff(), 0.5f) << "not saturated";
  ASSERT_FALSE(m.restRotations.empty());
  for (std::size_t i = 0; i < m.restRotations.size(); ++i) {
    const Eigen::Matrix3f& r = m.restRotations[i];
    EXPECT_TRUE((r.transpose() * r).isIdentity(1e-5f));
    EXPECT_NEAR(r.determinant(), 1.f, 1e-5f);
    EXPECT_TRUE(isStableRest(m.mesh, r)) << "rest " << i;
    // Each rest puts another side of the object down.
    for (std::size_t j = 0; j < i; ++j)
      EXPECT_GT((r.transpose() * Eigen::Vector3f::UnitZ() -
                 m.restRotations[j].transpose() * Eigen::Vector3f::UnitZ())
                    .norm(),
                1e-3f)
          << "rests " << j << " and " << i << " put the same side down";
  }
}

/// Height at which a ray straight down (just beside the z axis, off the lathe's poles) first
/// meets the mesh.
float firstHitDownTheAxis(const Mesh& mesh) {
  RayCaster caster;
  caster.addMesh(mesh);
  caster.commit();
  const RayHit hit = caster.cast({0.001f, 0.0007f, 1.f}, -Eigen::Vector3f::UnitZ());
  return 1.f - hit.t;
}

TEST(ObjectLibrary, EveryModelIsClosedSizedAndRestsStably) {
  const auto library = makeObjectLibrary(2 * kShapeKindCount, 7);
  ASSERT_EQ(library.size(), 2u * kShapeKindCount);
  for (int i = 0; i < 2 * kShapeKindCount; ++i) {
    EXPECT_EQ(library[i].id, i);
    expectValidModel(library[i]);
  }
}

TEST(ObjectLibrary, RestsHoldAcrossManySeeds) {
  for (std::uint64_t seed = 100; seed < 112; ++seed)
    for (const ObjectModel& m : makeObjectLibrary(kShapeKindCount, seed))
      expectValidModel(m);
}

TEST(ObjectLibrary, AnyKShapeKindCountConsecutiveIdsCoverEveryKind) {
  ASSERT_EQ(kShapeKindCount, 16);
  const auto library = makeObjectLibrary(40, 1);
  for (int start = 0; start + kShapeKindCount <= 40; ++start) {
    std::set<ShapeKind> kinds;
    for (int i = start; i < start + kShapeKindCount; ++i)
      kinds.insert(library[i].kind);
    EXPECT_EQ(kinds.size(), static_cast<std::size_t>(kShapeKindCount));
  }
  // The first nine kinds keep their ids; the later ones follow Banana.
  EXPECT_EQ(library[3].name, "capsule_003");
  EXPECT_EQ(library[8].name, "banana_008");
  EXPECT_EQ(library[9].name, "wedge_009");
  EXPECT_EQ(library[17].name, "cylinder_017");
  EXPECT_EQ(library[28].name, "bowl_028");
  EXPECT_EQ(library[31].name, "l_bracket_031");
  EXPECT_STREQ(shapeKindName(ShapeKind::Mug), "mug");
  EXPECT_STREQ(shapeKindName(ShapeKind::HexPrism), "hex_prism");
  std::set<std::string> names;
  for (int k = 0; k < kShapeKindCount; ++k) {
    const std::string name = shapeKindName(static_cast<ShapeKind>(k));
    EXPECT_NE(name, "unknown");
    for (const char c : name)
      EXPECT_TRUE((c >= 'a' && c <= 'z') || c == '_') << name;
    names.insert(name);
  }
  EXPECT_EQ(names.size(), static_cast<std::size_t>(kShapeKindCount));
}

TEST(ObjectLibrary, ColoursOfNeighboursDiffer) {
  const auto library = makeObjectLibrary(2 * kShapeKindCount, 7);
  for (std::size_t i = 0; i + 1 < library.size(); ++i)
    EXPECT_GT((library[i].color - library[i + 1].color).norm(), 0.2f) << i;
}

TEST(ObjectLibrary, SameSeedIsIdenticalAndOtherSeedsDiffer) {
  const int n = 2 * kShapeKindCount;
  const auto a = makeObjectLibrary(n, 7), b = makeObjectLibrary(n, 7);
  const auto c = makeObjectLibrary(n, 8), prefix = makeObjectLibrary(5, 7);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].mesh.vertices, b[i].mesh.vertices);
    EXPECT_EQ(a[i].mesh.triangles, b[i].mesh.triangles);
    EXPECT_EQ(a[i].color, b[i].color);
    EXPECT_NE(a[i].mesh.bounds().extent(), c[i].mesh.bounds().extent()) << a[i].name;
  }
  for (std::size_t i = 0; i < prefix.size(); ++i)
    EXPECT_EQ(prefix[i].mesh.vertices, a[i].mesh.vertices);
}

TEST(ObjectLibrary, RestRotationsPerKind) {
  const auto library = makeObjectLibrary(kShapeKindCount, 3);
  const auto rests = [&](ShapeKind k) { return library[static_cast<int>(k)].restRotations.size(); };
  EXPECT_EQ(rests(ShapeKind::Box), 6u);
  EXPECT_EQ(rests(ShapeKind::Cylinder), 2u);
  EXPECT_EQ(rests(ShapeKind::Cone), 2u);
  EXPECT_EQ(rests(ShapeKind::Bottle), 2u);
  EXPECT_EQ(rests(ShapeKind::Banana), 2u);
  EXPECT_EQ(rests(ShapeKind::Wedge), 5u);
  EXPECT_EQ(rests(ShapeKind::HexPrism), 2u);
  EXPECT_EQ(rests(ShapeKind::Ellipsoid), 1u);
  EXPECT_EQ(rests(ShapeKind::Bowl), 2u);
  EXPECT_EQ(rests(ShapeKind::Hammer), 2u);
  EXPECT_EQ(rests(ShapeKind::Disc), 2u);
  EXPECT_EQ(rests(ShapeKind::LBracket), 4u);
  // A lying banana keeps its bend in the table plane: its thinnest extent is vertical.
  const ObjectModel& banana = library[static_cast<int>(ShapeKind::Banana)];
  Mesh lying = banana.mesh;
  lying.transform(banana.restRotations[0], Eigen::Vector3f::Zero());
  const Eigen::Vector3f e = lying.bounds().extent();
  EXPECT_LT(e.z(), e.x());
  EXPECT_LT(e.z(), e.y());
}

TEST(ObjectLibrary, LaterKindsHaveTheirShapes) {
  for (std::uint64_t seed = 20; seed < 26; ++seed) {
    const auto library = makeObjectLibrary(kShapeKindCount, seed);
    const auto model = [&](ShapeKind k) -> const ObjectModel& {
      return library[static_cast<std::size_t>(k)];
    };
    // A bowl is open: down its axis the first surface is the floor, near the bottom.
    const Mesh& bowl = model(ShapeKind::Bowl).mesh;
    const Aabb box = bowl.bounds();
    const float floor = firstHitDownTheAxis(bowl) - box.min.z();
    EXPECT_GE(floor, 0.0099f) << seed;
    EXPECT_LE(floor, 0.5f * box.extent().z()) << seed;
    // A soap bar lies on its shortest axis; a disc is flat and wider than it is thick.
    const ObjectModel& ellipsoid = model(ShapeKind::Ellipsoid);
    Mesh lying = ellipsoid.mesh;
    lying.transform(ellipsoid.restRotations[0], Eigen::Vector3f::Zero());
    const Eigen::Vector3f e = lying.bounds().extent();
    EXPECT_EQ(e.minCoeff(), e.z()) << seed;
    const Eigen::Vector3f disc = model(ShapeKind::Disc).mesh.bounds().extent();
    EXPECT_LE(disc.z(), 0.03f);
    EXPECT_GT(disc.x(), 2.5f * disc.z());
    // A lying hammer touches the table with its head's four corners and its handle's flat.
    const ObjectModel& hammer = model(ShapeKind::Hammer);
    for (const Eigen::Matrix3f& r : hammer.restRotations) {
      Mesh h = hammer.mesh;
      h.transform(r, Eigen::Vector3f::Zero());
      const Aabb b = h.bounds();
      int nearTable = 0;
      for (const Eigen::Vector3f& v : h.vertices)
        nearTable += v.z() < b.min.z() + 1e-3f;
      EXPECT_GE(nearTable, 8) << seed;
    }
  }
}

TEST(ObjectLibrary, TippedPosesAreNotStable) {
  const Mesh box = makeBox({0.05f, 0.06f, 0.08f});
  EXPECT_TRUE(isStableRest(box, Eigen::Matrix3f::Identity()));
  EXPECT_FALSE(isStableRest(box, aboutX(45)));  // balanced on an edge
  EXPECT_FALSE(isStableRest(box, aboutX(20)));  // leaning on an edge
  EXPECT_FALSE(isStableRest(box, Eigen::AngleAxisf(0.7f, Eigen::Vector3f(1, 1, 1).normalized())
                                     .toRotationMatrix()));  // on a corner
  const Mesh cylinder = makeCylinder(0.03f, 0.1f);
  EXPECT_FALSE(isStableRest(cylinder, aboutX(10)));
  // A tall, thin box standing on its small face is still stable.
  EXPECT_TRUE(isStableRest(makeBox({0.02f, 0.02f, 0.18f}), Eigen::Matrix3f::Identity()));
  // A sphere touches the table at its pole, right under its centre of mass.
  EXPECT_TRUE(isStableRest(makeSphere(0.03f), Eigen::Matrix3f::Identity(), 1e-5f));
  EXPECT_THROW(isStableRest(box, Eigen::Matrix3f::Identity(), 0.f), Error);
}

TEST(ObjectLibrary, NegativeCountThrows) {
  EXPECT_THROW(makeObjectLibrary(-1, 0), Error);
  EXPECT_TRUE(makeObjectLibrary(0, 0).empty());
}

}  // namespace
}  // namespace graspscope
