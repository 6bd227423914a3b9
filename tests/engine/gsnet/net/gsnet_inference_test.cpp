// graspscope: tests/engine/gsnet/net/gsnet_inference_test.cpp — cloud → grasps through the plugin
// API.
#include <gtest/gtest.h>

#include <sys/resource.h>
#include <torch/torch.h>
#include <cmath>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include <Eigen/LU>

#include "engine/gsnet/gsnet_api.h"
#include "engine/gsnet/net/gsnet_inference.h"
#include "tests/engine/gsnet/net/gsnet_synthetic.h"

extern "C" const graspscope::gsnet::GsnetPluginApi* graspscopeGsnetPlugin();

namespace graspscope::gsnet {
namespace {

const GsnetPluginApi& api() {
  return *graspscopeGsnetPlugin();
}

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("graspscope_pipe_" + name)).string();
}

// A random-init network whose graspable head is biased so that every point is an object
// (objectGraspable) or none is; random heads would make the graspable set a coin toss.
GsnetNet biasedNet(const GsnetConfig& config, bool objectGraspable, std::uint64_t seed = 11) {
  torch::manual_seed(seed);
  GsnetNet net(config);
  torch::NoGradGuard noGrad;
  torch::Tensor bias = net->graspable->conv->bias;
  bias[0].fill_(objectGraspable ? -50.0 : 50.0);
  bias[1].fill_(objectGraspable ? 50.0 : -50.0);
  bias[2].fill_(1.0);
  net->eval();
  return net;
}

std::vector<Eigen::Vector3f> boxCloud(int n, std::uint32_t seed = 5) {
  return testing::boxScene(seed, n).points;
}

TEST(GsnetInference, ShapesAndRangesOnBoxes) {
  GsnetNet net = biasedNet(GsnetConfig::small(), true);
  const std::string path = tempPath("infer_small.pt");
  saveGsnet(net, path);
  InferenceOptions options;
  options.points = 3000;
  GsnetOutput out;
  api().predict(path, boxCloud(2500), options, out);  // fewer points than asked: resampled
  ASSERT_EQ(out.points.size(), 3000u);
  EXPECT_EQ(out.objectness.size(), 3000u);
  EXPECT_EQ(out.graspness.size(), 3000u);
  EXPECT_GT(out.graspableCount, 0u);
  const std::size_t m = out.seeds.size();
  ASSERT_GT(m, 0u);
  EXPECT_LE(m, 1024u);
  EXPECT_EQ(out.viewScores.size(), m * 300);
  ASSERT_EQ(out.topViews.size(), m);
  for (int v : out.topViews) {
    EXPECT_GE(v, 0);
    EXPECT_LT(v, 300);
  }
  EXPECT_EQ(out.graspScores.size(), m * 48);
  EXPECT_EQ(out.graspWidths.size(), m * 48);
  ASSERT_EQ(out.grasps.size(), m);
  for (std::size_t i = 0; i < m; ++i) {
    const Grasp& g = out.grasps[i];
    EXPECT_NEAR((g.rotation.transpose() * g.rotation - Eigen::Matrix3d::Identity()).norm(), 0,
                1e-5);
    EXPECT_NEAR(g.rotation.determinant(), 1.0, 1e-5);
    EXPECT_GE(g.width, 0.0);
    EXPECT_LE(g.width, 0.1 + 1e-9);
    EXPECT_TRUE(g.translation.isApprox(out.seeds[i].cast<double>()));
  }
  for (double ms : {out.msSample, out.msBackbone, out.msFps, out.msView, out.msGroup,
                    out.msOperation, out.msDecode})
    EXPECT_GE(ms, 0.0);
  std::filesystem::remove(path);
}

TEST(GsnetInference, UniformSeedsAblationSamplesAllPoints) {
  GsnetNet net = biasedNet(GsnetConfig::small(), false);  // nothing graspable…
  GsnetOutput out;
  InferenceOptions options;
  options.points = 2000;
  options.uniformSeeds = true;  // …but the ablation seeds over all points anyway
  predictGsnet(net, boxCloud(2000), options, out);
  EXPECT_EQ(out.graspableCount, 0u);
  EXPECT_EQ(out.seeds.size(), 1024u);
  EXPECT_EQ(out.grasps.size(), 1024u);
}

TEST(GsnetInference, ZeroGraspablePointsGiveNoSeedsNoCrash) {
  GsnetNet net = biasedNet(GsnetConfig::small(), false);
  GsnetOutput out;
  InferenceOptions options;
  options.points = 2000;
  predictGsnet(net, boxCloud(2000), options, out);
  EXPECT_EQ(out.points.size(), 2000u);
  EXPECT_EQ(out.objectness.size(), 2000u);
  EXPECT_EQ(out.graspableCount, 0u);
  EXPECT_TRUE(out.seeds.empty());
  EXPECT_TRUE(out.viewScores.empty());
  EXPECT_TRUE(out.grasps.empty());
}

TEST(GsnetInference, SavedModelPredictsIdenticallyAndReloadsWhenRewritten) {
  GsnetNet net = biasedNet(GsnetConfig::small(), true, 21);
  const std::vector<Eigen::Vector3f> cloud = boxCloud(2000, 9);
  InferenceOptions options;
  options.points = 2000;
  options.seed = 4;
  GsnetOutput direct, viaFile, again;
  predictGsnet(net, cloud, options, direct);
  const std::string path = tempPath("infer_saveload.pt");
  saveGsnet(net, path);
  api().predict(path, cloud, options, viaFile);
  EXPECT_EQ(direct.points, viaFile.points);
  EXPECT_EQ(direct.seeds, viaFile.seeds);
  // The weights are bit-identical after the round trip (GsnetWeights.SaveLoad...); the plugin
  // runs with its own torch thread count, and a different split of parallel float sums moves
  // results by an ulp, so outputs are compared to 1e-5.
  const auto near = [](const std::vector<float>& a, const std::vector<float>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
      if (std::abs(a[i] - b[i]) > 1e-5f) return false;
    return true;
  };
  EXPECT_TRUE(near(direct.viewScores, viaFile.viewScores));
  EXPECT_EQ(direct.topViews, viaFile.topViews);
  EXPECT_TRUE(near(direct.graspScores, viaFile.graspScores));
  EXPECT_TRUE(near(direct.graspWidths, viaFile.graspWidths));
  ASSERT_EQ(direct.grasps.size(), viaFile.grasps.size());
  for (std::size_t i = 0; i < direct.grasps.size(); ++i) {
    const auto a = direct.grasps[i].toRow(), b = viaFile.grasps[i].toRow();
    for (std::size_t k = 0; k < a.size(); ++k)
      EXPECT_NEAR(a[k], b[k], 1e-5) << i << " column " << k;
  }
  // Other weights at the same path: the plugin's cache notices and reloads.
  GsnetNet other = biasedNet(GsnetConfig::small(), true, 22);
  saveGsnet(other, path);
  api().predict(path, cloud, options, again);
  EXPECT_NE(direct.graspScores, again.graspScores);
  std::filesystem::remove(path);
}

TEST(GsnetInference, DescribeReadsWidthsAndNamesBadFiles) {
  const std::string path = tempPath("describe.pt");
  GsnetNet net(GsnetConfig::small());
  saveGsnet(net, path);
  const ModelInfo info = api().describe(path);
  EXPECT_EQ(info.width, "small");
  EXPECT_EQ(info.seedDim, 128);
  EXPECT_EQ(info.cropDim, 64);
  EXPECT_EQ(info.epochs, 0);
  const std::string missing = tempPath("missing_model.pt");
  std::filesystem::remove(missing);
  try {
    api().describe(missing);
    ADD_FAILURE() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
  const std::string corrupt = tempPath("corrupt_model.pt");
  std::ofstream(corrupt) << "not a torch archive";
  try {
    api().describe(corrupt);
    ADD_FAILURE() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(corrupt), std::string::npos) << e.what();
  }
  GsnetOutput out;
  EXPECT_THROW(api().predict(corrupt, boxCloud(100), {}, out), std::runtime_error);
  std::filesystem::remove(path);
  std::filesystem::remove(corrupt);
}

// Measurements (run with --gtest_also_run_disabled_tests): paper width on a 15,000-point cloud
// with most points graspable (FPS over ~all of them: the slow end), through the plugin.
void timePaperPredict(bool viaPlugin) {
  GsnetNet net = biasedNet(GsnetConfig::paper(), true);
  const std::string path = tempPath("infer_paper.pt");
  saveGsnet(net, path);
  const std::vector<Eigen::Vector3f> cloud = testing::boxScene(3, 20000, 6, 0.35f).points;
  for (int run = 0; run < 4; ++run) {
    GsnetOutput out;
    if (viaPlugin)
      api().predict(path, cloud, {}, out);
    else
      predictGsnet(net, cloud, {}, out);
    const double total = out.msSample + out.msBackbone + out.msFps + out.msView + out.msGroup +
                         out.msOperation + out.msDecode;
    std::printf(
        "run %d: total %.0f ms | sample %.0f backbone+graspable %.0f fps %.0f view %.0f group %.0f "
        "crop+swad %.0f decode %.0f | graspable %zu seeds %zu\n",
        run, total, out.msSample, out.msBackbone, out.msFps, out.msView, out.msGroup,
        out.msOperation, out.msDecode, out.graspableCount, out.seeds.size());
  }
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  std::printf("peak RSS %.0f MiB\n", static_cast<double>(ru.ru_maxrss) / 1024.0);
  std::filesystem::remove(path);
}

TEST(GsnetPipelineTiming, DISABLED_PredictPaperWidth15kViaPlugin) {
  timePaperPredict(true);
}
TEST(GsnetPipelineTiming, DISABLED_PredictPaperWidth15kDirect) {
  timePaperPredict(false);
}

}  // namespace
}  // namespace graspscope::gsnet
