// graspscope: tests/engine/gsnet/net/sparse_conv_test.cpp — sparse convolution against dense torch.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <algorithm>
#include <cstdlib>

#include <set>

#include "engine/gsnet/net/sparse_conv.h"

namespace graspscope::gsnet {
namespace {

constexpr int kBatch = 2;
constexpr int kGrid = 8;   // dense grid per axis (even: strided cells align with the grid)
constexpr int kShift = 4;  // sparse coordinate = (grid index − kShift)·ts, exercising floor(−x)

// A random occupied grid: grid indices (N,4) int64 (batch, i, j, k) of active sites.
torch::Tensor randomSites(double occupancy, std::uint64_t seed) {
  torch::manual_seed(seed);
  const torch::Tensor mask = torch::rand({kBatch, kGrid, kGrid, kGrid}) < occupancy;
  return mask.nonzero();
}

torch::Tensor toSparseCoords(const torch::Tensor& sites, int ts) {
  torch::Tensor c = sites.clone();
  c.narrow(1, 1, 3).sub_(kShift).mul_(ts);
  return c;
}

// Row of each site in a dense (B, g, g, g) volume flattened batch-major.
torch::Tensor linearIndex(const torch::Tensor& sites, int g) {
  return ((sites.select(1, 0) * g + sites.select(1, 1)) * g + sites.select(1, 2)) * g +
         sites.select(1, 3);
}

// Scatters (N,C) features onto a dense (B,C,g,g,g) volume (differentiable).
torch::Tensor toDense(const torch::Tensor& feats, const torch::Tensor& sites, int g) {
  const auto c = feats.size(1);
  torch::Tensor flat = torch::zeros({kBatch * g * g * g, c}, feats.options());
  flat = flat.index_add(0, linearIndex(sites, g), feats);
  return flat.view({kBatch, g, g, g, c}).permute({0, 4, 1, 2, 3});
}

// Dense (B,C,g,g,g) values at the given sites → (N,C).
torch::Tensor atSites(const torch::Tensor& dense, const torch::Tensor& sites) {
  const auto c = dense.size(1), g = dense.size(2);
  return dense.permute({0, 2, 3, 4, 1}).reshape({-1, c}).index_select(0, linearIndex(sites, g));
}

// Sparse weight (K, Cin, Cout) with K enumerated z fastest → (kx, ky, kz, Cin, Cout).
torch::Tensor kernel5d(const torch::Tensor& w, int k) {
  return w.view({k, k, k, w.size(1), w.size(2)});
}

struct GradPair {
  torch::Tensor sparseOut, denseOut, sparseFeatGrad, denseFeatGrad, sparseWGrad, denseWGrad;
};

void expectClose(const torch::Tensor& a, const torch::Tensor& b, const char* what) {
  ASSERT_EQ(a.sizes(), b.sizes()) << what;
  const double err = (a - b).abs().max().item<double>();
  EXPECT_LT(err, 1e-9 * (1.0 + b.abs().max().item<double>())) << what;
}

void expectPair(const GradPair& p) {
  expectClose(p.sparseOut, p.denseOut, "values");
  expectClose(p.sparseFeatGrad, p.denseFeatGrad, "feature gradient");
  expectClose(p.sparseWGrad, p.denseWGrad, "weight gradient");
}

// Stride-1 sparse conv (kernel k, tensor stride ts) vs conv3d with padding (k−1)/2. torch's
// conv3d is a cross-correlation, out[u] = Σ_k w[k]·in[u + k − pad], and the sparse conv is
// out[u] = Σ_o W[o]·in[u + o·ts] with o = k − (k−1)/2, so the dense kernel is W reshaped to
// (kx,ky,kz) and permuted to (Cout, Cin, kx, ky, kz): no flip. Only active outputs compare.
GradPair stride1Case(int k, int ts, std::uint64_t seed) {
  const torch::Tensor sites = randomSites(0.35, seed);
  const int cin = 3, cout = 4;
  SparseConvolution conv(SparseConvOptions{cin, cout, k, 1, false, false});
  conv->to(torch::kDouble);
  const torch::Tensor feats = torch::randn({sites.size(0), cin}, torch::kDouble).requires_grad_();
  SparseTensor in;
  in.manager = std::make_shared<CoordinateManager>(toSparseCoords(sites, ts), ts);
  in.coords = in.manager->coordinates(ts);
  in.feats = feats;
  in.stride = ts;
  const SparseTensor out = conv->forward(in);
  EXPECT_EQ(out.stride, ts);
  EXPECT_TRUE(out.coords.equal(in.coords));
  const torch::Tensor g = torch::randn_like(out.feats);
  (out.feats * g).sum().backward();

  const torch::Tensor fd = feats.detach().clone().requires_grad_();
  const torch::Tensor wd = conv->weight.detach().clone().requires_grad_();
  const torch::Tensor dense = torch::conv3d(
      toDense(fd, sites, kGrid), kernel5d(wd, k).permute({4, 3, 0, 1, 2}), {}, 1, (k - 1) / 2);
  const torch::Tensor denseOut = atSites(dense, sites);
  (denseOut * g).sum().backward();
  return {out.feats.detach(), denseOut.detach(),   feats.grad(),
          fd.grad(),          conv->weight.grad(), wd.grad()};
}

TEST(SparseConv, Stride1Kernel3MatchesDenseConv3d) {
  expectPair(stride1Case(3, 1, 11));
}
TEST(SparseConv, Stride1Kernel5MatchesDenseConv3d) {
  expectPair(stride1Case(5, 1, 12));
}
TEST(SparseConv, Stride1Kernel3AtTensorStride4MatchesDense) {
  expectPair(stride1Case(3, 4, 13));
}
TEST(SparseConv, Kernel1IsPointwise) {
  expectPair(stride1Case(1, 1, 14));
}

// k2 s2: the output lives on floor(in/2)·2; out[m] = Σ_{o∈{0,1}³} W[o]·in[2m + o]. conv3d with
// kernel 2, stride 2, no padding computes Σ_k w[k]·in[2m + k]: same alignment (the cell's
// minimum corner is offset 0), again no flip. kShift is even so the cells coincide.
TEST(SparseConv, Kernel2Stride2MatchesDenseStridedConv3d) {
  const torch::Tensor sites = randomSites(0.3, 21);
  const int cin = 3, cout = 5;
  SparseConvolution conv(SparseConvOptions{cin, cout, 2, 2, false, false});
  conv->to(torch::kDouble);
  const torch::Tensor feats = torch::randn({sites.size(0), cin}, torch::kDouble).requires_grad_();
  const SparseTensor in = makeSparseTensor(toSparseCoords(sites, 1), feats);
  const SparseTensor out = conv->forward(in);
  ASSERT_EQ(out.stride, 2);
  // Output coordinates = the distinct cells, each a multiple of 2.
  std::set<std::vector<std::int64_t>> cells;
  const torch::Tensor c = in.coords;
  for (std::int64_t r = 0; r < c.size(0); ++r) {
    std::vector<std::int64_t> v{c[r][0].item<std::int64_t>()};
    for (int a = 1; a < 4; ++a) {
      const auto x = c[r][a].item<std::int64_t>();
      v.push_back((x >= 0 ? x / 2 : (x - 1) / 2) * 2);
    }
    cells.insert(v);
  }
  ASSERT_EQ(out.rows(), static_cast<std::int64_t>(cells.size()));
  EXPECT_EQ(out.coords.remainder(2).narrow(1, 1, 3).abs().sum().item<std::int64_t>(), 0);
  const torch::Tensor g = torch::randn_like(out.feats);
  (out.feats * g).sum().backward();

  const torch::Tensor fd = feats.detach().clone().requires_grad_();
  const torch::Tensor wd = conv->weight.detach().clone().requires_grad_();
  const torch::Tensor dense =
      torch::conv3d(toDense(fd, sites, kGrid), kernel5d(wd, 2).permute({4, 3, 0, 1, 2}), {}, 2);
  torch::Tensor outSites = out.coords.clone();
  outSites.narrow(1, 1, 3).div_(2, "floor").add_(kShift / 2);
  const torch::Tensor denseOut = atSites(dense, outSites);
  (denseOut * g).sum().backward();
  expectPair({out.feats.detach(), denseOut.detach(), feats.grad(), fd.grad(), conv->weight.grad(),
              wd.grad()});
}

// Transposed k2 s2 onto the cached fine set: fine p gets W[o]·coarse[u] with u its cell and
// o = p − u. conv_transpose3d (kernel 2, stride 2) writes out[2m + k] += w[k]·in[m], weight
// (Cin, Cout, kx, ky, kz): the same alignment, no flip. Dense evaluates every fine site of an
// occupied cell; only the cached (active) fine sites compare.
TEST(SparseConv, TransposedKernel2Stride2MatchesDenseConvTranspose3d) {
  const torch::Tensor sites = randomSites(0.3, 31);
  const int cin = 4, cout = 3;
  const SparseTensor fine =
      makeSparseTensor(toSparseCoords(sites, 1), torch::zeros({sites.size(0), 1}, torch::kDouble));
  fine.manager->stridedMap(1, 2);  // creates the coarse set, as a strided conv would
  SparseTensor coarse;
  coarse.manager = fine.manager;
  coarse.stride = 2;
  coarse.coords = fine.manager->coordinates(2);
  const torch::Tensor feats =
      torch::randn({coarse.coords.size(0), cin}, torch::kDouble).requires_grad_();
  coarse.feats = feats;
  SparseConvolution conv(SparseConvOptions{cin, cout, 2, 2, true, false});
  conv->to(torch::kDouble);
  const SparseTensor out = conv->forward(coarse);
  ASSERT_EQ(out.stride, 1);
  ASSERT_TRUE(out.coords.equal(fine.coords));
  const torch::Tensor g = torch::randn_like(out.feats);
  (out.feats * g).sum().backward();

  torch::Tensor coarseSites = coarse.coords.clone();
  coarseSites.narrow(1, 1, 3).div_(2, "floor").add_(kShift / 2);
  const torch::Tensor fd = feats.detach().clone().requires_grad_();
  const torch::Tensor wd = conv->weight.detach().clone().requires_grad_();
  const torch::Tensor dense = torch::conv_transpose3d(
      toDense(fd, coarseSites, kGrid / 2), kernel5d(wd, 2).permute({3, 4, 0, 1, 2}), {}, 2);
  const torch::Tensor denseOut = atSites(dense, sites);
  (denseOut * g).sum().backward();
  expectPair({out.feats.detach(), denseOut.detach(), feats.grad(), fd.grad(), conv->weight.grad(),
              wd.grad()});
}

TEST(SparseConv, KernelOffsetsEnumerateZFastest) {
  const auto k2 = kernelOffsets(2);
  ASSERT_EQ(k2.size(), 8u);
  EXPECT_EQ(k2[1], (std::array<int, 3>{0, 0, 1}));
  EXPECT_EQ(k2[2], (std::array<int, 3>{0, 1, 0}));
  EXPECT_EQ(k2[4], (std::array<int, 3>{1, 0, 0}));
  const auto k3 = kernelOffsets(3);
  EXPECT_EQ(k3.front(), (std::array<int, 3>{-1, -1, -1}));
  EXPECT_EQ(k3[13], (std::array<int, 3>{0, 0, 0}));
  EXPECT_EQ(k3.back(), (std::array<int, 3>{1, 1, 1}));
}

TEST(SparseConv, RejectsDuplicateAndUnpackableCoordinates) {
  const torch::Tensor dup = torch::tensor({0, 1, 2, 3, 0, 1, 2, 3}, torch::kInt).view({2, 4});
  EXPECT_THROW(makeSparseTensor(dup, torch::ones({2, 3})), std::invalid_argument);
  EXPECT_THROW(packCoordinate(0, 1 << 20, 0, 0), std::out_of_range);
  EXPECT_THROW(packCoordinate(kMaxBatchIndex + 1, 0, 0, 0), std::out_of_range);
  const SparseTensor a = makeSparseTensor(dup.narrow(0, 0, 1), torch::ones({1, 3}));
  const SparseTensor b = makeSparseTensor(dup.narrow(0, 0, 1), torch::ones({1, 2}));
  EXPECT_THROW(sparseCat(a, b), std::invalid_argument);  // different managers
  EXPECT_EQ(sparseCat(a, a.withFeatures(torch::ones({1, 2}))).channels(), 5);
}

TEST(SparseConv, SparseQuantizeFloorsAndMapsEveryPoint) {
  const torch::Tensor pts = torch::tensor({0.0012, 0.0, 0.0, 0.0049, 0.001, 0.002,  // voxel 0
                                           -0.0001, 0.0, 0.0, 0.0101, -0.0051, 0.3012},
                                          torch::kDouble)
                                .view({2, 2, 3});
  const QuantizedCloud q = sparseQuantize(pts, 0.005);
  ASSERT_EQ(q.coords.size(0), 3);
  EXPECT_TRUE(q.coords[2].equal(torch::tensor({1, 2, -2, 60}, torch::kInt)));
  EXPECT_TRUE(q.coords[1].equal(torch::tensor({1, -1, 0, 0}, torch::kInt)));
  EXPECT_TRUE(q.quantize2original.equal(torch::tensor({0, 0, 1, 2}, torch::kLong)));
  EXPECT_EQ(q.feats.sizes(), torch::IntArrayRef({3, 3}));
}

// Finite differences through a whole BasicBlock (with the 1×1 shortcut, BN in training mode).
TEST(SparseConv, BasicBlockGradientMatchesFiniteDifferences) {
  const torch::Tensor sites = randomSites(0.3, 41);
  BasicBlock block(3, 5);
  block->to(torch::kDouble);
  block->train();
  const torch::Tensor feats = torch::randn({sites.size(0), 3}, torch::kDouble).requires_grad_();
  const SparseTensor in = makeSparseTensor(toSparseCoords(sites, 1), feats);
  const torch::Tensor g = torch::randn({sites.size(0), 5}, torch::kDouble);
  auto loss = [&](const torch::Tensor& f) {
    return (block->forward(in.withFeatures(f)).feats * g).sum();
  };
  loss(feats).backward();
  const torch::Tensor w = block->conv1->weight;
  const torch::Tensor ws = block->downsampleConv->weight;
  const double eps = 1e-6;
  torch::NoGradGuard noGrad;
  auto numeric = [&](const torch::Tensor& param, std::int64_t flat) {
    torch::Tensor view = param.view({-1});
    const double v0 = view[flat].item<double>();
    view[flat] = v0 + eps;
    const double up = loss(feats).item<double>();
    view[flat] = v0 - eps;
    const double down = loss(feats).item<double>();
    view[flat] = v0;
    return (up - down) / (2 * eps);
  };
  for (std::int64_t i = 0; i < 8; ++i) {
    const std::int64_t fi = (i * 37) % feats.numel(), wi = (i * 53) % w.numel(),
                       si = (i * 7) % ws.numel();
    EXPECT_NEAR(feats.grad().view({-1})[fi].item<double>(), numeric(feats, fi), 1e-6);
    EXPECT_NEAR(w.grad().view({-1})[wi].item<double>(), numeric(w, wi), 1e-6);
    EXPECT_NEAR(ws.grad().view({-1})[si].item<double>(), numeric(ws, si), 1e-6);
  }
}

}  // namespace
}  // namespace graspscope::gsnet
