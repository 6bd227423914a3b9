// graspscope: tests/engine/geometry/mesh_repair_test.cpp — repairMesh on meshes broken by hand:
// a seam of doubled vertices welded, a degenerate and a repeated triangle removed, unused
// vertices dropped, parts counted.
#include <gtest/gtest.h>

#include "engine/geometry/mesh_repair.h"

namespace graspscope {
namespace {

// A closed tetrahedron; `offset` moves it.
Mesh tetrahedron(float offset = 0) {
  Mesh m;
  m.vertices = {{offset, 0, 0}, {offset + 1, 0, 0}, {offset, 1, 0}, {offset, 0, 1}};
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return m;
}

TEST(MeshRepair, WeldsSeamsAndDropsBadTriangles) {
  Mesh m = tetrahedron();
  // Triangle 3 gets its own copies of its corners (an STL-like seam): open until welded.
  m.vertices.push_back(m.vertices[1]);
  m.vertices.push_back(m.vertices[2]);
  m.vertices.push_back(m.vertices[3]);
  m.triangles[3] = {4, 5, 6};
  m.triangles.emplace_back(0, 0, 1);       // a repeated corner
  m.triangles.emplace_back(0, 1, 1);       // another
  m.triangles.emplace_back(2, 1, 0);       // the same three vertices as triangle 0
  m.vertices.emplace_back(5.f, 5.f, 5.f);  // used by nothing
  m.vertices.emplace_back(0.5f, 0.f, 0.f);
  m.triangles.emplace_back(0, 1, 8);  // no area: three points on one line
  EXPECT_FALSE(isWatertight(m));
  const MeshRepairReport r = repairMesh(m);
  EXPECT_EQ(r.welded, 3u);
  EXPECT_EQ(r.degenerate, 3u);
  EXPECT_EQ(r.duplicates, 1u);
  EXPECT_EQ(r.unused, 2u);  // the far point and the collinear one
  EXPECT_EQ(r.components, 1u);
  EXPECT_TRUE(r.watertight);
  EXPECT_EQ(m.vertices.size(), 4u);
  EXPECT_EQ(m.triangles.size(), 4u);
  EXPECT_NEAR(m.volume(), 1.0 / 6, 1e-6);
}

TEST(MeshRepair, CountsPartsAndLeavesAGoodMeshAlone) {
  Mesh two = tetrahedron();
  two.append(tetrahedron(3));
  const Mesh before = two;
  const MeshRepairReport r = repairMesh(two);
  EXPECT_EQ(r.components, 2u);
  EXPECT_TRUE(r.watertight);
  EXPECT_EQ(r.welded + r.degenerate + r.duplicates + r.unused, 0u);
  EXPECT_EQ(two.vertices, before.vertices);
  EXPECT_EQ(two.triangles, before.triangles);
}

}  // namespace
}  // namespace graspscope
