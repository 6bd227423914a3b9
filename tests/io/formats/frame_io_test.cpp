// graspscope: tests/io/formats/frame_io_test.cpp — frame folders: the real GraspNet frame, the
// synthetic fixture, and every way a folder can be broken.
#include <gtest/gtest.h>

#include "engine/core/error.h"
#include "io/dataset/input.h"
#include "io/formats/frame_loader.h"
#include "io/formats/mat_file.h"
#include "io/formats/png_io.h"
#include "tests/support/frame_fixtures.h"
#include "tests/support/test_paths.h"

namespace graspscope {
namespace {
namespace fs = std::filesystem;

TEST(RealFrame, BackProjectsTo513688PointsWithExactCoordinates) {
  GRASPSCOPE_REQUIRE_REAL_FRAME();
  const io::LoadedInput in = io::loadInput(test::realFrameDir().string(), {});
  ASSERT_TRUE(in.frame);
  EXPECT_EQ(in.frame->width, 1280);
  EXPECT_EQ(in.frame->height, 720);
  EXPECT_DOUBLE_EQ(in.frame->factorDepth, 1000.0);
  EXPECT_EQ(in.frame->clsIndexes, (std::vector<int>{1, 3, 6, 9, 23, 27, 52, 62, 39}));
  ASSERT_EQ(in.cloud.size(), 513688u);
  // Expected values computed independently with NumPy, exactly as GraspNet's
  // create_point_cloud_from_depth_image does (float64, then float32), mask & depth > 0.
  struct Row {
    std::size_t index;
    std::int32_t pixel;
    float x, y, z;
  };
  const Row rows[] = {
      {0, 242, -0.2567371428012848f, -0.2374783307313919f, 0.4090000092983246f},
      {1, 243, -0.25671565532684326f, -0.23805895447731018f, 0.4099999964237213f},
      {1000, 1790, -0.08297310024499893f, -0.2362513244152069f, 0.40799999237060547f},
      {256844, 452474, -0.003406006842851639f, -0.010372238233685493f, 0.48500001430511475f},
      {513687, 921240, 0.2541244626045227f, 0.31831932067871094f, 0.5699999928474426f},
  };
  for (const Row& r : rows) {
    EXPECT_EQ(in.pixelIndex[r.index], r.pixel);
    EXPECT_EQ(in.cloud.positions[r.index].x(), r.x) << r.index;
    EXPECT_EQ(in.cloud.positions[r.index].y(), r.y) << r.index;
    EXPECT_EQ(in.cloud.positions[r.index].z(), r.z) << r.index;
  }
}

TEST(RealFrame, WithoutTheMaskKeepsEveryValidDepthPixel) {
  GRASPSCOPE_REQUIRE_REAL_FRAME();
  io::InputOptions o;
  o.useWorkspaceMask = false;
  EXPECT_EQ(io::loadInput(test::realFrameDir().string(), o).cloud.size(), 825160u);
}

TEST(RealFrame, LabelImageGivesObjectIds) {
  GRASPSCOPE_REQUIRE_REAL_FRAME();
  io::InputOptions o;
  o.labelPath = test::realLabelPath().string();
  const io::LoadedInput in = io::loadInput(test::realFrameDir().string(), o);
  const ScalarField* label = in.cloud.field("label");
  ASSERT_NE(label, nullptr);
  std::set<int> ids;
  for (float v : label->values)
    ids.insert(int(v));
  EXPECT_EQ(ids, (std::set<int>{0, 1, 3, 6, 9, 23, 27, 39, 52, 62}));
}

TEST(RealFrame, MetaPosesAreObjectToCamera) {
  GRASPSCOPE_REQUIRE_REAL_FRAME();
  RgbdFrame f;
  io::readMeta((test::realFrameDir() / "meta.mat").string(), f);
  ASSERT_EQ(f.poses.size(), 9u);
  for (const auto& p : f.poses) {
    const Eigen::Matrix3d r = p.leftCols<3>();
    EXPECT_TRUE((r * r.transpose()).isIdentity(1e-5));
    EXPECT_GT(p(2, 3), 0.2);  // objects are in front of the camera
  }
}

TEST(SyntheticFrame, LoadsWithMaskAndColours) {
  const fs::path dir = test::freshOutputDir("synthetic_frame");
  test::writeSyntheticFrame(dir, {.mask = true});
  const io::LoadedInput in = io::loadInput(dir.string(), {});
  ASSERT_TRUE(in.frame);
  // Left half kept by the mask, minus the one missing depth pixel at (0, 0).
  EXPECT_EQ(in.cloud.size(), 32u * 48u - 1u);
  EXPECT_EQ(in.cloud.colors[0], (Rgb8{4, 0, 128}));  // pixel (1, 0)
  EXPECT_FLOAT_EQ(in.cloud.positions[0].z(), test::syntheticDepthMm(1, 0) / 1000.f);
}

class BrokenFrame : public ::testing::TestWithParam<test::FrameDefect> {};

TEST_P(BrokenFrame, ErrorNamesTheFileAndTheProblem) {
  const test::FrameDefect& d = GetParam();
  const fs::path dir = test::freshOutputDir("broken_frame_" + d.name);
  test::writeDefectiveFrame(dir, d);
  try {
    io::loadInput(dir.string(), {});
    FAIL() << d.name << ": loaded without error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(test::defectPath(dir, d).string()), std::string::npos) << what;
    EXPECT_NE(what.find(d.messagePart), std::string::npos) << what;
  }
}

INSTANTIATE_TEST_SUITE_P(AllDefects, BrokenFrame, ::testing::ValuesIn(test::allFrameDefects()),
                         [](const auto& info) { return info.param.name; });

TEST(MatFile, DimensionsBeyondTheFileAreRefusedBeforeAllocating) {
  // 20000 x 10000 doubles (1.6 GB) declared in a 200-byte file: matio would allocate it all.
  const std::string path =
      std::string(GRASPSCOPE_SOURCE_DIR) + "/tests/fuzz/regressions/mat_dims_beyond_data.mat";
  const io::MatFile mat(path);
  ASSERT_TRUE(mat.has("poses"));
  try {
    (void)mat.get("poses");
    FAIL() << "accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("20000x10000"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(MatFile, RoundTripsColumnMajorArrays) {
  const fs::path dir = test::freshOutputDir("mat_roundtrip");
  io::MatArray a;
  a.dims = {2, 3};
  a.values = {1, 2, 3, 4, 5, 6};
  a.storedAs = io::MatClass::Single;
  io::writeMat((dir / "x.mat").string(), {{"a", a}});
  const io::MatFile f((dir / "x.mat").string());
  const io::MatArray b = f.get("a");
  EXPECT_EQ(b.dims, a.dims);
  EXPECT_EQ(b.values, a.values);
  EXPECT_EQ(b.at(1, 2), 6.0);
  EXPECT_EQ(b.storedAs, io::MatClass::Single);
  EXPECT_THROW(f.get("missing"), Error);
}

TEST(Png, SixteenBitRoundTripIsExact) {
  const fs::path dir = test::freshOutputDir("png16");
  std::vector<std::uint16_t> v = {0, 1, 255, 256, 1000, 65535};
  io::writePngGray16((dir / "d.png").string(), 3, 2, v);
  const io::PngImage img = io::readPng((dir / "d.png").string());
  EXPECT_EQ(img.bitDepth, 16);
  EXPECT_EQ(img.channels, 1);
  EXPECT_EQ(img.data16, v);
}

}  // namespace
}  // namespace graspscope
