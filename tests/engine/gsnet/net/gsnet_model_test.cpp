// graspscope: tests/engine/gsnet/net/gsnet_model_test.cpp — backbone, heads, training and weight
// files.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <algorithm>
#include <cstdlib>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "engine/gsnet/net/gsnet_loss.h"
#include "engine/gsnet/net/gsnet_model.h"

namespace graspscope::gsnet {
namespace {

// Uniform points in a 30 cm box 40–70 cm in front of the camera: (B,N,3).
torch::Tensor randomCloud(std::int64_t batch, std::int64_t n, std::uint64_t seed) {
  torch::manual_seed(seed);
  return torch::rand({batch, n, 3}) * 0.3 + torch::tensor({-0.15f, -0.15f, 0.4f});
}

// A tabletop-like cloud: a tilted table plane plus a few boxes and spheres on it, (1,N,3).
torch::Tensor tabletopCloud(std::int64_t n, std::uint64_t seed) {
  torch::manual_seed(seed);
  const std::int64_t nTable = n / 2, nObj = n - nTable;
  torch::Tensor uv =
      torch::rand({nTable, 2}) * torch::tensor({0.8f, 0.6f}) - torch::tensor({0.4f, 0.3f});
  torch::Tensor table = torch::stack(
      {uv.select(1, 0), uv.select(1, 1), 0.7f + 0.4f * uv.select(1, 1)}, 1);  // tilted plane
  // Spheres of radius 3–6 cm sitting on the table (camera-side surface points).
  const int nSpheres = 8;
  torch::Tensor centres = torch::rand({nSpheres, 2}) * 0.5 - 0.25;
  torch::Tensor radii = torch::rand({nSpheres}) * 0.03 + 0.03;
  torch::Tensor which = torch::randint(nSpheres, {nObj});
  torch::Tensor dir = torch::randn({nObj, 3});
  dir = dir / dir.norm(2, 1, true);
  dir.select(1, 2).copy_(-dir.select(1, 2).abs());  // face the camera
  torch::Tensor c = centres.index_select(0, which), r = radii.index_select(0, which);
  torch::Tensor cz = 0.7f + 0.4f * c.select(1, 1) - r;
  torch::Tensor obj = torch::stack({c.select(1, 0), c.select(1, 1), cz}, 1) + dir * r.unsqueeze(1);
  return torch::cat({table, obj}, 0).unsqueeze(0);
}

struct Input {
  SparseTensor sparse;
  torch::Tensor q2o;
  torch::Tensor points;
};

Input quantize(const torch::Tensor& points) {
  const QuantizedCloud q = sparseQuantize(points, 0.005);
  return {makeSparseTensor(q.coords, q.feats), q.quantize2original, points};
}

// Rotations from QR of random matrices (B,M,3,3).
torch::Tensor randomRotations(std::int64_t b, std::int64_t m) {
  return std::get<0>(torch::linalg::qr(torch::randn({b, m, 3, 3})));
}

TEST(GsnetBackbone, PaperWidthsShapes) {
  const Input in = quantize(randomCloud(1, 2000, 1));
  MinkUNet14D net(MinkUNetConfig::paper());
  net->eval();
  torch::NoGradGuard noGrad;
  const SparseTensor out = net->forward(in.sparse);
  EXPECT_EQ(out.stride, 1);
  EXPECT_EQ(out.feats.sizes(), torch::IntArrayRef({in.sparse.rows(), 512}));
  EXPECT_TRUE(out.coords.equal(in.sparse.coords));
  EXPECT_TRUE(torch::isfinite(out.feats).all().item<bool>());
  for (int s : {1, 2, 4, 8, 16})
    EXPECT_TRUE(in.sparse.manager->hasStride(s)) << s;
}

TEST(GsnetBackbone, SmallConfigTwoBatchesShapes) {
  const Input in = quantize(randomCloud(2, 1500, 2));
  GsnetNet net(GsnetConfig::small());
  const PointFeatures f = net->encode(in.sparse, in.q2o, 2, 1500);
  EXPECT_EQ(f.features.sizes(), torch::IntArrayRef({2, 128, 1500}));
  EXPECT_EQ(f.objectness.sizes(), torch::IntArrayRef({2, 2, 1500}));
  EXPECT_EQ(f.graspness.sizes(), torch::IntArrayRef({2, 1500}));
  // Points of one voxel share its feature.
  const auto v0 = in.q2o[0].item<std::int64_t>();
  const auto same = (in.q2o == v0).nonzero().view({-1});
  for (std::int64_t i = 1; i < same.numel(); ++i)
    EXPECT_TRUE(
        f.features[0].select(1, same[i].item<std::int64_t>()).equal(f.features[0].select(1, 0)));
}

TEST(GsnetHeads, ShapesAndViewSelection) {
  torch::manual_seed(3);
  const GsnetConfig cfg = GsnetConfig::small();
  GsnetNet net(cfg);
  const std::int64_t b = 2, m = 40, k = 16;
  const torch::Tensor seeds = torch::randn({b, cfg.seedDim(), m});
  net->eval();
  const ApproachOutput a = net->approach(seeds);
  EXPECT_EQ(a.viewScore.sizes(), torch::IntArrayRef({b, m, 300}));
  EXPECT_TRUE(a.topViewInds.equal(a.viewScore.argmax(2)));
  EXPECT_TRUE(a.seedFeatures.allclose(seeds + a.resFeatures));
  EXPECT_GE(a.resFeatures.min().item<float>(), 0.0f);
  net->train();
  const ApproachOutput t = net->approach(seeds);
  EXPECT_EQ(t.topViewInds.sizes(), torch::IntArrayRef({b, m}));
  EXPECT_GE(t.topViewInds.min().item<std::int64_t>(), 0);
  EXPECT_LT(t.topViewInds.max().item<std::int64_t>(), 300);
  // The normalised minimum has probability 0: never drawn.
  EXPECT_FALSE(t.topViewInds.eq(t.viewScore.argmin(2)).any().item<bool>());
  const SwadOutput s = net->grasp(torch::rand({b, m, 3}), a.seedFeatures,
                                  torch::randint(m, {b, m, k}), randomRotations(b, m));
  EXPECT_EQ(s.score.sizes(), torch::IntArrayRef({b, m, 12, 4}));
  EXPECT_EQ(s.width.sizes(), torch::IntArrayRef({b, m, 12, 4}));
}

TEST(GsnetHeads, SwadChannelIsScoreAngleDepth) {
  SWADNet swad(8, 12, 4);
  {
    torch::NoGradGuard noGrad;
    swad->convSwad->weight.zero_();
    swad->convSwad->bias.copy_(torch::arange(96, torch::kFloat));
  }
  const SwadOutput o = swad->forward(torch::randn({2, 8, 5}));
  for (int a = 0; a < 12; ++a)
    for (int d = 0; d < 4; ++d) {
      EXPECT_EQ(o.score[1][3][a][d].item<float>(), static_cast<float>(0 * 48 + a * 4 + d));
      EXPECT_EQ(o.width[0][4][a][d].item<float>(), static_cast<float>(1 * 48 + a * 4 + d));
    }
}

TEST(GsnetHeads, CloudCropGroupsInTheGripperFrame) {
  CloudCrop crop(4, 8, 0.05);
  const torch::Tensor xyz = torch::rand({1, 3, 3});
  const torch::Tensor feat = torch::randn({1, 4, 3});
  const torch::Tensor idx = torch::tensor({0, 2, 1, 1, 0, 0}, torch::kLong).view({1, 3, 2});
  const torch::Tensor rot = randomRotations(1, 3);
  const torch::Tensor g = crop->group(xyz, feat, idx, rot);
  ASSERT_EQ(g.sizes(), torch::IntArrayRef({1, 7, 3, 2}));
  // Seed 0, sample 1 = point 2: ((p2 − p0)/0.05) as a row vector times R0.
  const torch::Tensor expect =
      torch::matmul(((xyz[0][2] - xyz[0][0]) / 0.05).unsqueeze(0), rot[0][0]);
  EXPECT_TRUE(
      g[0].narrow(0, 0, 3).select(1, 0).select(1, 1).allclose(expect.view({3}), 1e-5, 1e-6));
  EXPECT_TRUE(g[0].narrow(0, 3, 4).select(1, 1).select(1, 0).equal(feat[0].select(1, 1)));
  EXPECT_EQ(crop->forward(xyz, feat, idx, rot).sizes(), torch::IntArrayRef({1, 8, 3}));
}

struct Batch {
  Input in;
  GsnetLossInputs labels;
  torch::Tensor seedIdx, groupIdx, rot;
};

Batch tinyProblem() {
  Batch b;
  b.in = quantize(randomCloud(1, 400, 5));
  const std::int64_t m = 32;
  b.seedIdx = torch::randperm(400).narrow(0, 0, m);
  b.groupIdx = torch::randint(m, {1, m, 16});
  b.rot = randomRotations(1, m);
  b.labels.objectnessLabel = torch::randint(2, {1, 400});
  b.labels.graspnessLabel = torch::rand({1, 400});
  b.labels.viewLabel = torch::rand({1, m, 300});
  b.labels.scoreLabel = torch::rand({1, m, 12, 4}) - 0.3;
  b.labels.scoreLabel.clamp_min_(0.0);
  b.labels.widthLabel = torch::rand({1, m, 12, 4}) * 0.1;
  return b;
}

GsnetLosses runLoss(GsnetNet& net, const Batch& b) {
  const PointFeatures f = net->encode(b.in.sparse, b.in.q2o, 1, 400);
  const torch::Tensor seeds = f.features.index_select(2, b.seedIdx);
  const torch::Tensor xyz = b.in.points.index_select(1, b.seedIdx);
  const ApproachOutput a = net->approach(seeds);
  const SwadOutput s = net->grasp(xyz, a.seedFeatures, b.groupIdx, b.rot);
  GsnetLossInputs l = b.labels;
  l.objectnessScore = f.objectness;
  l.graspnessScore = f.graspness;
  l.viewScore = a.viewScore;
  l.scorePred = s.score;
  l.widthPred = s.width;
  return computeGsnetLoss(l);
}

TEST(GsnetTraining, AdamStepsLowerTheLoss) {
  torch::manual_seed(6);
  const Batch b = tinyProblem();
  GsnetNet net(GsnetConfig::small());
  net->train();
  torch::optim::Adam opt(net->parameters(), torch::optim::AdamOptions(1e-3));
  double first = 0, last = 0;
  for (int step = 0; step < 10; ++step) {
    opt.zero_grad();
    const GsnetLosses l = runLoss(net, b);
    l.total.backward();
    opt.step();
    (step == 0 ? first : last) = l.total.item<double>();
  }
  EXPECT_LT(last, 0.9 * first) << "first " << first << " last " << last;
}

std::string tempPath(const char* name) {
  return (std::filesystem::temp_directory_path() / name).string();
}

TEST(GsnetWeights, SaveLoadGivesIdenticalOutputs) {
  torch::manual_seed(7);
  const Batch b = tinyProblem();
  GsnetNet net(GsnetConfig::small());
  net->train();
  runLoss(net, b);  // moves the BN running statistics away from their defaults
  net->eval();
  const std::string path = tempPath("graspscope_gsnet_small.pt");
  saveGsnet(net, path);
  EXPECT_EQ(readGsnetConfig(path), GsnetConfig::small());
  GsnetNet loaded = loadGsnet(path);
  loaded->eval();
  torch::NoGradGuard noGrad;
  const GsnetLosses l1 = runLoss(net, b), l2 = runLoss(loaded, b);
  EXPECT_EQ(l1.total.item<double>(), l2.total.item<double>());
  const auto p1 = net->named_parameters(), p2 = loaded->named_parameters();
  for (const auto& kv : p1)
    EXPECT_TRUE(kv.value().equal(p2[kv.key()])) << kv.key();
  const auto b1 = net->named_buffers(), b2 = loaded->named_buffers();
  for (const auto& kv : b1)
    EXPECT_TRUE(kv.value().equal(b2[kv.key()])) << kv.key();
  std::filesystem::remove(path);
}

TEST(GsnetWeights, MismatchedWidthsAndCorruptFilesFailClearly) {
  GsnetNet net(GsnetConfig::small());
  const std::string path = tempPath("graspscope_gsnet_mismatch.pt");
  saveGsnet(net, path);
  GsnetConfig other = GsnetConfig::small();
  other.cropDim = 32;
  other.backbone.planes[3] = 80;
  GsnetNet wrong(other);
  try {
    loadGsnetWeights(wrong, path);
    FAIL() << "no exception";
  } catch (const GsnetFileError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    EXPECT_NE(msg.find("cropDim 64 vs 32"), std::string::npos) << msg;
    EXPECT_NE(msg.find("planes[3] 64 vs 80"), std::string::npos) << msg;
  }
  // Truncated and garbage files.
  const auto size = std::filesystem::file_size(path);
  std::filesystem::resize_file(path, size / 2);
  EXPECT_THROW(loadGsnetWeights(net, path), GsnetFileError);
  {
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f << "not a torch archive at all";
  }
  try {
    loadGsnet(path);
    FAIL() << "no exception";
  } catch (const GsnetFileError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  // A valid torch archive that is not a GSNet file.
  {
    torch::serialize::OutputArchive a;
    a.write("something", torch::ones({2}));
    a.save_to(path);
  }
  EXPECT_THROW(readGsnetConfig(path), GsnetFileError);
  EXPECT_THROW(loadGsnet(tempPath("graspscope_no_such_file.pt")), GsnetFileError);
  std::filesystem::remove(path);
}

long peakRssKb() {
  std::ifstream s("/proc/self/status");
  std::string line;
  while (std::getline(s, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::stol(line.substr(6));
  return -1;
}

// Timing at the paper's widths on a 15,000-point tabletop cloud (run with
// --gtest_also_run_disabled_tests --gtest_filter=*Timing*).
TEST(GsnetTiming, DISABLED_PaperWidthForward15k) {
  std::printf("intra-op threads %d\n", at::get_num_threads());
  const torch::Tensor pts = tabletopCloud(15000, 8);
  GsnetNet net(GsnetConfig::paper());
  net->eval();
  torch::NoGradGuard noGrad;
  const std::int64_t m = 1024;
  const torch::Tensor seedIdx = torch::randperm(15000).narrow(0, 0, m);
  const torch::Tensor groupIdx = torch::randint(m, {1, m, 16});
  const torch::Tensor rot = randomRotations(1, m);
  using Clock = std::chrono::steady_clock;
  for (int rep = 0; rep < 3; ++rep) {
    const auto t0 = Clock::now();
    const Input in = quantize(pts);
    const auto t1 = Clock::now();
    const PointFeatures f = net->encode(in.sparse, in.q2o, 1, 15000);
    const auto t2 = Clock::now();
    const ApproachOutput a = net->approach(f.features.index_select(2, seedIdx));
    const SwadOutput s = net->grasp(pts.index_select(1, seedIdx), a.seedFeatures, groupIdx, rot);
    const auto t3 = Clock::now();
    auto ms = [](auto d) { return std::chrono::duration<double, std::milli>(d).count(); };
    std::printf(
        "rep %d: voxels %lld quantize %.1f ms, backbone+graspable %.1f ms, heads %.1f ms, "
        "total %.1f ms, peak RSS %ld MB\n",
        rep, static_cast<long long>(in.sparse.rows()), ms(t1 - t0), ms(t2 - t1), ms(t3 - t2),
        ms(t3 - t0), peakRssKb() / 1024);
    ASSERT_EQ(s.score.sizes(), torch::IntArrayRef({1, m, 12, 4}));
  }
}

}  // namespace
}  // namespace graspscope::gsnet
