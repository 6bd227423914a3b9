// graspscope: tests/io/formats/prediction_bundle_test.cpp — GSNet end_points bundles.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/error.h"
#include "io/formats/npz.h"
#include "io/formats/prediction_bundle.h"
#include "tests/support/test_paths.h"

namespace graspscope {
namespace {
namespace fs = std::filesystem;

io::PredictionBundle sampleBundle(std::size_t n, std::size_t m) {
  io::PredictionBundle b;
  for (std::size_t i = 0; i < n; ++i) {
    b.points.emplace_back(0.01f * i, 0.f, 0.5f);
    b.objectness.push_back(i % 2 ? 0.9f : 0.1f);
    b.graspness.push_back(0.001f * i);
  }
  for (std::size_t k = 0; k < m; ++k) {
    b.seeds.emplace_back(0.f, 0.01f * k, 0.5f);
    b.topViews.push_back(static_cast<int>(k % 300));
  }
  b.viewScores.assign(m * 300, 0.25f);
  b.graspScores.assign(m * 48, 0.5f);
  b.graspWidths.assign(m * 48, 0.06f);
  b.grasps.resize(m);
  return b;
}

TEST(PredictionBundle, RoundTripsWithGsnetKeysAndBatchDimension) {
  const fs::path dir = test::freshOutputDir("bundle_roundtrip");
  const std::string path = (dir / "b.npz").string();
  io::writePredictionBundle(path, sampleBundle(40, 8));
  const io::NpzReader z(path);
  EXPECT_EQ(z.read("point_clouds").shape, (std::vector<std::size_t>{1, 40, 3}));
  EXPECT_EQ(z.read("objectness_score").shape, (std::vector<std::size_t>{1, 2, 40}));
  EXPECT_EQ(z.read("grasp_score_pred").shape, (std::vector<std::size_t>{1, 8, 12, 4}));
  const io::PredictionBundle b = io::readPredictionBundle(path);
  ASSERT_EQ(b.pointCount(), 40u);
  ASSERT_EQ(b.seedCount(), 8u);
  EXPECT_NEAR(b.objectness[1], 0.9f, 1e-5f);    // logits back to P(object)
  EXPECT_NEAR(b.graspWidths[0], 0.06f, 1e-6f);  // GSNet stores 10 × width
  EXPECT_EQ(b.topViews[7], 7);
  EXPECT_EQ(b.grasps.size(), 8u);
}

TEST(PredictionBundle, AnySubsetAndNoBatchDimension) {
  const fs::path dir = test::freshOutputDir("bundle_subset");
  const std::vector<float> pts = {0, 0, 1, 0, 1, 1};
  const std::vector<float> g = {0.2f, 0.7f};
  io::writeNpz((dir / "s.npz").string(), {{"point_clouds", io::DType::Float32, {2, 3}, pts.data()},
                                          {"graspness_score", io::DType::Float32, {2}, g.data()}});
  const io::PredictionBundle b = io::readPredictionBundle((dir / "s.npz").string());
  EXPECT_EQ(b.pointCount(), 2u);
  EXPECT_FLOAT_EQ(b.graspness[1], 0.7f);
  EXPECT_TRUE(b.seeds.empty());
}

TEST(PredictionBundle, DisagreeingShapesNameTheKey) {
  const fs::path dir = test::freshOutputDir("bundle_bad");
  const std::vector<float> pts(30, 0.f), obj(2 * 9, 0.f), seeds(12, 0.f), views(4 * 299, 0.f);
  const auto expectError = [&](const std::vector<io::NpzMember>& members, const std::string& part) {
    const std::string path = (dir / "x.npz").string();
    io::writeNpz(path, members);
    try {
      io::readPredictionBundle(path);
      ADD_FAILURE() << "accepted; expected " << part;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  expectError(
      {{"point_clouds", io::DType::Float32, {10, 3}, pts.data()},
       {"objectness_score", io::DType::Float32, {2, 9}, obj.data()}},
      "x.npz[objectness_score]: has shape (2, 9) but point_clouds' 10 points needs (2, 10)");
  expectError({{"xyz_graspable", io::DType::Float32, {4, 3}, seeds.data()},
               {"view_score", io::DType::Float32, {4, 299}, views.data()}},
              "x.npz[view_score]: has shape (4, 299) but xyz_graspable's 4 seeds needs (4, 300)");
  expectError({{"point_clouds", io::DType::Float32, {3, 10}, pts.data()}}, "x.npz[point_clouds]");
  expectError({{"unrelated", io::DType::Float32, {3}, pts.data()}}, "holds none of GSNet's keys");
  const std::vector<float> batch2(2 * 5 * 3, 0.f);
  io::writeNpz((dir / "b2.npz").string(),
               {{"point_clouds", io::DType::Float32, {2, 5, 3}, batch2.data()}});
  EXPECT_EQ(io::readPredictionBundle((dir / "b2.npz").string(), 1).pointCount(), 5u);
  EXPECT_THROW(io::readPredictionBundle((dir / "b2.npz").string(), 2), Error);
}

}  // namespace
}  // namespace graspscope
