// graspscope: tests/io/formats/cloud_files_test.cpp — .ply (Open3D), .pcd (PCL), .npy clouds.
#include <gtest/gtest.h>

#include <fstream>

#include "engine/core/error.h"
#include "io/dataset/input.h"
#include "io/formats/cloud_files.h"
#include "io/formats/npy.h"
#include "tests/support/test_paths.h"

namespace graspscope {
namespace {
namespace fs = std::filesystem;

void writeText(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
}

const char* kAsciiPly =
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float "
    "z\n"
    "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty float "
    "quality\nend_header\n"
    "0 0 0 255 0 0 0.5\n1 0 0 0 255 0 0.25\n0 1 0.5 0 0 255 1\n";

const char* kAsciiPcd =
    "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z rgb intensity\nSIZE 4 4 4 4 4\nTYPE F F F U F\n"
    "COUNT 1 1 1 1 1\nWIDTH 2\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\n"
    "0.1 0.2 0.3 16711680 7\n1 2 3 255 9\n";

TEST(CloudFiles, AsciiPlyWithColoursAndACustomProperty) {
  const fs::path dir = test::freshOutputDir("ply_ascii");
  writeText(dir / "c.ply", kAsciiPly);
  const PointCloud c = io::readPly((dir / "c.ply").string());
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c.positions[2], Eigen::Vector3f(0, 1, 0.5f));
  ASSERT_TRUE(c.hasColors());
  EXPECT_EQ(c.colors[1], (Rgb8{0, 255, 0}));
  ASSERT_NE(c.field("quality"), nullptr);
  EXPECT_FLOAT_EQ(c.field("quality")->values[1], 0.25f);
}

TEST(CloudFiles, PlyHeaderIsStrictButCommentsMayBeUtf8) {
  const fs::path dir = test::freshOutputDir("ply_header");
  const std::string body =
      "element vertex 1\nproperty float x\nproperty float y\nproperty float z\nend_header\n1 2 3\n";
  writeText(dir / "utf8.ply",
            "ply\nformat ascii 1.0\ncomment scann\xc3\xa9 par \xc3\xa9quipe\n" + body);
  EXPECT_EQ(io::readPly((dir / "utf8.ply").string()).positions.size(), 1u);
  // Control bytes, high bytes outside comments, and lines PLY does not have are refused.
  writeText(dir / "ff.ply",
            "ply\nformat ascii 1.0\nelement vertex\x0c 1\nproperty float x\n"
            "property float y\nproperty float z\nend_header\n1 2 3\n");
  writeText(dir / "high.ply", "ply\nformat ascii 1.0\nelement v\xc3\xa9rtex 1\n" + body);
  writeText(dir / "prop.ply",
            "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
            "property float y\nproperty float z\nproperty end_header\n"
            "end_header\n1 2 3\n");
  writeText(dir / "twice.ply",
            "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
            "property float x\nproperty float y\nproperty float z\n"
            "end_header\n1 1 2 3\n");
  for (const char* name : {"ff.ply", "high.ply", "prop.ply", "twice.ply"}) {
    try {
      (void)io::readPly((dir / name).string());
      ADD_FAILURE() << name << " was read";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("not a PLY"), std::string::npos) << e.what();
    }
  }
}

TEST(CloudFiles, BinaryPlyRoundTrip) {
  const fs::path dir = test::freshOutputDir("ply_binary");
  PointCloud c;
  c.positions = {{1, 2, 3}, {-1, 0.5f, 2}};
  c.colors = {{10, 20, 30}, {40, 50, 60}};
  io::writePly((dir / "c.ply").string(), c);
  const PointCloud d = io::readPly((dir / "c.ply").string());
  EXPECT_EQ(d.positions, c.positions);
  EXPECT_EQ(d.colors, c.colors);
}

TEST(CloudFiles, AsciiPcdWithPackedRgbAndIntensity) {
  const fs::path dir = test::freshOutputDir("pcd_ascii");
  writeText(dir / "c.pcd", kAsciiPcd);
  const PointCloud c = io::readPcd((dir / "c.pcd").string());
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.positions[1], Eigen::Vector3f(1, 2, 3));
  EXPECT_EQ(c.colors[0], (Rgb8{255, 0, 0}));
  EXPECT_EQ(c.colors[1], (Rgb8{0, 0, 255}));
  ASSERT_NE(c.field("intensity"), nullptr);
  EXPECT_EQ(c.field("intensity")->values[1], 9.f);
}

TEST(CloudFiles, NpyCloudsAreNx3Floats) {
  const fs::path dir = test::freshOutputDir("npy_cloud");
  const double xyz[6] = {1, 2, 3, 4, 5, 6};
  io::writeNpy((dir / "ok.npy").string(), io::DType::Float64, {2, 3}, xyz);
  const PointCloud c = io::readNpyCloud((dir / "ok.npy").string());
  EXPECT_EQ(c.positions[1], Eigen::Vector3f(4, 5, 6));
  io::writeNpy((dir / "wide.npy").string(), io::DType::Float64, {3, 2}, xyz);
  EXPECT_THROW(io::readNpyCloud((dir / "wide.npy").string()), Error);
  const std::int32_t ints[3] = {1, 2, 3};
  io::writeNpy((dir / "int.npy").string(), io::DType::Int32, {1, 3}, ints);
  EXPECT_THROW(io::readNpyCloud((dir / "int.npy").string()), Error);
}

TEST(CloudFiles, NaNPointsAreRefusedUnlessDropped) {
  const fs::path dir = test::freshOutputDir("nan_clouds");
  const float xyz[9] = {0, 0, 0, NAN, 1, 1, 2, 2, 2};
  io::writeNpy((dir / "nan.npy").string(), io::DType::Float32, {3, 3}, xyz);
  writeText(dir / "nan.ply",
            "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty "
            "float z\n"
            "end_header\n0 0 0\nnan 1 1\n");
  writeText(dir / "nan.pcd",
            "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\n"
            "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\nnan nan nan\n1 1 1\n");
  for (const char* name : {"nan.npy", "nan.ply", "nan.pcd"}) {
    const std::string path = (dir / name).string();
    try {
      io::loadInput(path, {});
      ADD_FAILURE() << name << " loaded";
    } catch (const Error& e) {
      EXPECT_EQ(e.path(), path);
      EXPECT_NE(std::string(e.what()).find("NaN or infinite"), std::string::npos) << e.what();
    }
    io::InputOptions drop;
    drop.dropNonFinite = true;
    EXPECT_EQ(io::loadInput(path, drop).cloud.size(), std::string(name) == "nan.npy" ? 2u : 1u);
  }
}

TEST(CloudFiles, CorruptAndMissingFilesNameThemselves) {
  const fs::path dir = test::freshOutputDir("corrupt_clouds");
  writeText(dir / "bad.ply",
            "ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\nend_header\n1\n");
  writeText(dir / "bad.pcd", "not a pcd at all\n");
  for (const char* name :
       {"bad.ply", "bad.pcd", "missing.ply", "missing.pcd", "missing.npy", "cloud.xyz"}) {
    const std::string path = (dir / name).string();
    try {
      io::loadInput(path, {});
      ADD_FAILURE() << name << " loaded";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  }
}

TEST(Input, FieldsAttachFromNpyAndMustMatchTheCloud) {
  const fs::path dir = test::freshOutputDir("field_npy");
  const float g[3] = {0.1f, 0.2f, 0.3f};
  io::writeNpy((dir / "g.npy").string(), io::DType::Float32, {3, 1}, g);
  const double xyz[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  io::writeNpy((dir / "c.npy").string(), io::DType::Float64, {3, 3}, xyz);
  io::InputOptions o;
  o.fields = {{"graspness", (dir / "g.npy").string()}};
  const io::LoadedInput in = io::loadInput((dir / "c.npy").string(), o);
  EXPECT_FLOAT_EQ(in.cloud.field("graspness")->values[2], 0.3f);
  io::writeNpy((dir / "short.npy").string(), io::DType::Float32, {2}, g);
  o.fields = {{"graspness", (dir / "short.npy").string()}};
  EXPECT_THROW(io::loadInput((dir / "c.npy").string(), o), Error);
}

}  // namespace
}  // namespace graspscope
