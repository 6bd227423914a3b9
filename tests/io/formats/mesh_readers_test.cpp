// graspscope: tests/io/formats/mesh_readers_test.cpp — a cube written as ASCII and binary PLY
// (both byte orders) and as ASCII and binary STL reads back as the same closed mesh; broken
// files are refused with what is wrong.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>

#include "engine/core/error.h"
#include "engine/geometry/mesh_repair.h"
#include "io/formats/mesh_readers.h"
#include "tests/support/test_paths.h"

namespace graspscope {
namespace {
namespace fs = std::filesystem;

// A 4 cm cube: 8 corners, 12 outward triangles.
Mesh cube() {
  Mesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back((i & 1) ? 0.02f : -0.02f, (i & 2) ? 0.02f : -0.02f,
                            (i & 4) ? 0.02f : -0.02f);
  const int f[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                        {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (const auto& t : f)
    m.triangles.emplace_back(t[0], t[1], t[2]);
  return m;
}

void write(const fs::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary) << bytes;
}

template <class T>
std::string raw(T v, bool big = false) {
  std::string s(sizeof v, '\0');
  std::memcpy(s.data(), &v, sizeof v);
  if (big) std::reverse(s.begin(), s.end());
  return s;
}

std::string plyHeader(const char* format, std::size_t v, std::size_t f) {
  return std::string("ply\nformat ") + format + " 1.0\ncomment a cube\nelement vertex " +
         std::to_string(v) + "\nproperty float x\nproperty float y\nproperty float z\n" +
         "property uchar red\nelement face " + std::to_string(f) +
         "\nproperty list uchar int vertex_indices\nend_header\n";
}

void expectCube(const Mesh& m) {
  EXPECT_EQ(m.vertices.size(), 8u);
  EXPECT_EQ(m.triangles.size(), 12u);
  EXPECT_TRUE(isWatertight(m));
  EXPECT_NEAR(m.volume(), 0.04 * 0.04 * 0.04, 1e-9);
}

TEST(MeshReaders, ReadTheSameCubeFromEveryFormat) {
  const fs::path dir = test::freshOutputDir("mesh_readers");
  const Mesh c = cube();
  std::string ascii = plyHeader("ascii", 8, 12);
  for (const auto& v : c.vertices)
    ascii += std::to_string(v.x()) + " " + std::to_string(v.y()) + " " + std::to_string(v.z()) +
             " 255\n";
  for (const auto& t : c.triangles)
    ascii += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) +
             "\n";
  write(dir / "a.ply", ascii);
  expectCube(io::readMeshFile((dir / "a.ply").string()));
  for (const bool big : {false, true}) {
    std::string b = plyHeader(big ? "binary_big_endian" : "binary_little_endian", 8, 12);
    for (const auto& v : c.vertices)
      b += raw(v.x(), big) + raw(v.y(), big) + raw(v.z(), big) + raw<std::uint8_t>(255);
    for (const auto& t : c.triangles)
      b += raw<std::uint8_t>(3) + raw<std::int32_t>(t[0], big) + raw<std::int32_t>(t[1], big) +
           raw<std::int32_t>(t[2], big);
    write(dir / "b.PLY", b);
    expectCube(io::readMeshFile((dir / "b.PLY").string()));
  }
  std::string stl = "solid cube\n", bin(80, ' ');
  bin += raw<std::uint32_t>(12);
  for (const auto& t : c.triangles) {
    stl += " facet normal 0 0 0\n  outer loop\n";
    bin += raw(0.f) + raw(0.f) + raw(0.f);
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3f& v = c.vertices[static_cast<std::size_t>(t[k])];
      stl += "   vertex " + std::to_string(v.x()) + " " + std::to_string(v.y()) + " " +
             std::to_string(v.z()) + "\n";
      bin += raw(v.x()) + raw(v.y()) + raw(v.z());
    }
    stl += "  endloop\n endfacet\n";
    bin += raw<std::uint16_t>(0);
  }
  write(dir / "a.stl", stl + "endsolid cube\n");
  write(dir / "b.stl", bin);
  expectCube(io::readMeshFile((dir / "a.stl").string()));  // corners welded into 8 vertices
  expectCube(io::readMeshFile((dir / "b.stl").string()));
}

TEST(MeshReaders, RefuseBrokenFilesNamingTheProblem) {
  const fs::path dir = test::freshOutputDir("mesh_readers_bad");
  const auto refuses = [&](const std::string& name, const std::string& bytes,
                           const std::string& part) {
    write(dir / name, bytes);
    try {
      io::readMeshFile((dir / name).string());
      ADD_FAILURE() << name << " was read";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  };
  refuses("cloud.ply",
          "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
          "property float z\nend_header\n0 0 0\n",
          "has no faces");
  refuses("short.ply", plyHeader("binary_little_endian", 8, 12) + "abc", "truncated PLY");
  refuses("index.ply", plyHeader("ascii", 3, 1) + "0 0 0 1\n1 0 0 1\n0 1 0 1\n3 0 1 7\n",
          "refers to vertex 7 of 3");
  refuses("nan.ply", plyHeader("ascii", 3, 1) + "nan 0 0 1\n1 0 0 1\n0 1 0 1\n3 0 1 2\n",
          "not a number");
  refuses("cut.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n",
          "not three per facet");
  refuses("noise.stl", std::string(100, 'x'), "neither an ASCII STL");
  refuses("mesh.off", "OFF\n", "not a mesh graspscope reads");
  // Counts no file of this size can hold are refused before anything is allocated.
  refuses("huge.ply", plyHeader("binary_little_endian", 3000000000u, 1) + "x", "claims 3000000000");
  refuses("empty_element.ply",
          "ply\nformat ascii 1.0\nelement junk 1000000000000\nelement face 1\n"
          "property list uchar int vertex_indices\nend_header\n3 0 1 2\n",
          "has 1000000000000 records but no properties");
  std::string nanStl(80, ' ');
  nanStl += raw<std::uint32_t>(1) + std::string(12, '\0');
  const float bad[9] = {std::nanf(""), 0, 0, 1, 0, 0, 0, 1, 0};
  for (float v : bad)
    nanStl += raw(v);
  nanStl += raw<std::uint16_t>(0);
  refuses("nan.stl", nanStl, "facet 0 has a coordinate that is not a number");
}

}  // namespace
}  // namespace graspscope
