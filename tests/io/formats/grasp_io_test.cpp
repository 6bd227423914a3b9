// graspscope: tests/io/formats/grasp_io_test.cpp — GraspGroup .npy files and .npz archives.
#include <gtest/gtest.h>

#include <fstream>

#include "engine/core/error.h"
#include "io/formats/grasp_files.h"
#include "io/formats/npy.h"
#include "io/formats/npz.h"
#include "tests/support/test_paths.h"

namespace graspscope {
namespace {
namespace fs = std::filesystem;

std::vector<double> identityRow(double score) {
  return {score, 0.05, 0.02, 0.02, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0.1, 0.2, 0.3, -1};
}

TEST(GraspFiles, SavedAsFloat64AndReadBackFromFloat32Too) {
  const fs::path dir = test::freshOutputDir("grasp_files");
  GraspGroup g = {Grasp::fromRow(identityRow(0.9).data()), Grasp::fromRow(identityRow(0.1).data())};
  io::writeGraspGroup((dir / "g.npy").string(), g);
  const io::NpyArray raw = io::readNpy((dir / "g.npy").string());
  EXPECT_EQ(raw.dtype, io::DType::Float64);
  EXPECT_EQ(raw.shape, (std::vector<std::size_t>{2, 17}));
  EXPECT_EQ(io::readGraspGroup((dir / "g.npy").string())[1].toRow(), g[1].toRow());

  std::vector<float> f;
  for (double v : identityRow(0.5))
    f.push_back(static_cast<float>(v));
  io::writeNpy((dir / "f32.npy").string(), io::DType::Float32, {1, 17}, f.data());
  EXPECT_FLOAT_EQ(
      static_cast<float>(io::readGraspGroup((dir / "f32.npy").string())[0].translation.z()), 0.3f);

  io::writeGraspGroup((dir / "empty.npy").string(), {});
  EXPECT_TRUE(io::readGraspGroup((dir / "empty.npy").string()).empty());
}

TEST(GraspFiles, BadGroupsAreRefusedWithTheRow) {
  const fs::path dir = test::freshOutputDir("grasp_files_bad");
  const auto expectError = [&](const std::string& name, const std::string& part) {
    try {
      io::readGraspGroup((dir / name).string());
      ADD_FAILURE() << name << " accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
      EXPECT_EQ(e.path(), (dir / name).string());
    }
  };
  std::vector<double> r16(16, 0.0);
  io::writeNpy((dir / "n16.npy").string(), io::DType::Float64, {1, 16}, r16.data());
  expectError("n16.npy", "is (1, 16) float64; a GraspGroup is (N, 17)");
  auto nan = identityRow(0.5);
  nan[14] = std::nan("");
  io::writeNpy((dir / "nan.npy").string(), io::DType::Float64, {1, 17}, nan.data());
  expectError("nan.npy", "grasp row 0 has a non-finite ty");
  auto skew = identityRow(0.5);
  skew[5] = 0.3;  // R01
  std::vector<double> two = identityRow(0.4);
  two.insert(two.end(), skew.begin(), skew.end());
  io::writeNpy((dir / "skew.npy").string(), io::DType::Float64, {2, 17}, two.data());
  expectError("skew.npy", "grasp row 1 has a rotation that is not a rotation matrix");
  auto mirror = identityRow(0.5);
  mirror[12] = -1;  // det = −1
  io::writeNpy((dir / "mirror.npy").string(), io::DType::Float64, {1, 17}, mirror.data());
  expectError("mirror.npy", "det = -1");
  auto rounded = identityRow(0.5);
  rounded[4] = 1 + 1e-6;  // float32 rounding is tolerated
  io::writeNpy((dir / "rounded.npy").string(), io::DType::Float64, {1, 17}, rounded.data());
  EXPECT_NO_THROW(io::readGraspGroup((dir / "rounded.npy").string()));
}

TEST(Npz, StoredAndDeflatedMembersRoundTrip) {
  const fs::path dir = test::freshOutputDir("npz");
  const std::vector<float> a = {1, 2, 3, 4, 5, 6};
  const std::vector<std::uint8_t> b = {1, 0, 1};
  for (bool compress : {false, true}) {
    const std::string path = (dir / (compress ? "c.npz" : "s.npz")).string();
    io::writeNpz(path,
                 {{"points", io::DType::Float32, {2, 3}, a.data()},
                  {"mask", io::DType::Bool, {3}, b.data()}},
                 compress);
    const io::NpzReader z(path);
    EXPECT_EQ(z.names(), (std::vector<std::string>{"points", "mask"}));
    EXPECT_EQ(z.read("points").toFloat(), a);
    EXPECT_EQ(z.read("mask").toInt64(), (std::vector<std::int64_t>{1, 0, 1}));
    try {
      z.read("scores");
      ADD_FAILURE();
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("has no array 'scores' (it holds: points, mask)"),
                std::string::npos)
          << e.what();
    }
  }
  std::ofstream(dir / "bad.npz") << "not a zip";
  EXPECT_THROW(io::NpzReader((dir / "bad.npz").string()), Error);
}

}  // namespace
}  // namespace graspscope
