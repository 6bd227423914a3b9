// graspscope: engine/gsnet/net/sparse_conv.cpp — sparse convolution, batch norm and BasicBlock.
#include "engine/gsnet/net/sparse_conv.h"

#include <torch/torch.h>

#include <ATen/Parallel.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace graspscope::gsnet {

SparseConvolutionImpl::SparseConvolutionImpl(SparseConvOptions options) : options_(options) {
  const auto& o = options_;
  if (o.inChannels < 1 || o.outChannels < 1 || o.kernelSize < 1 || o.stride < 1)
    throw std::invalid_argument("gsnet: sparse conv sizes must be positive");
  if (o.stride > 1 && (o.kernelSize != o.stride || o.stride % 2 != 0))
    throw std::invalid_argument(
        "gsnet: a strided sparse conv needs an even kernel = stride (got k" +
        std::to_string(o.kernelSize) + " s" + std::to_string(o.stride) + ")");
  if (o.transposed && o.stride == 1)
    throw std::invalid_argument("gsnet: a transposed sparse conv needs stride > 1");
  const std::int64_t volume = static_cast<std::int64_t>(o.kernelSize) * o.kernelSize * o.kernelSize;
  weight = register_parameter("weight", torch::empty({volume, o.inChannels, o.outChannels}));
  if (o.bias) bias = register_parameter("bias", torch::empty({o.outChannels}));
  resetParameters();
}

void SparseConvolutionImpl::resetParameters() {
  torch::NoGradGuard noGrad;
  const double volume = static_cast<double>(weight.size(0));
  // ME.utils.kaiming_normal_(mode="fan_out") reads fan_out as C_out · kernel volume.
  weight.normal_(0.0, std::sqrt(2.0) / std::sqrt(volume * options_.outChannels));
  if (bias.defined()) {
    const double bound = 1.0 / std::sqrt(volume * options_.inChannels);
    bias.uniform_(-bound, bound);
  }
}

namespace {

// Inference (no autograd): the output rows are split into one range per thread, and each
// thread runs every offset on its own rows — gather its pairs (a contiguous run, since every
// entry's outRows ascend), one single-threaded GEMM, scatter-add — so the GEMMs run on all
// threads (torch's mm does not split them: OpenBLAS is pinned to one thread, see
// gsnet_plugin.cpp) and no two threads touch one output row. Each row's arithmetic is the same
// whatever the split, so results do not depend on the thread count.
torch::Tensor applyKernelMapNoGrad(const torch::Tensor& feats, const torch::Tensor& weight,
                                   const torch::Tensor& bias, const KernelMap& map,
                                   std::int64_t outRows) {
  const torch::Tensor x = feats.contiguous();
  const torch::Tensor w = weight.contiguous();
  const std::int64_t cin = x.size(1), cout = w.size(2);
  torch::Tensor out = torch::empty({outRows, cout}, x.options());
  const torch::Tensor b = bias.defined() ? bias.contiguous() : torch::Tensor();
  const float* xp = x.data_ptr<float>();
  float* op = out.data_ptr<float>();
  const std::int64_t threads = std::max(1, at::get_num_threads());
  const std::int64_t grain = std::max<std::int64_t>(64, (outRows + threads - 1) / threads);
  at::parallel_for(0, outRows, grain, [&](std::int64_t u0, std::int64_t u1) {
    // Grad mode is thread-local and OpenMP's workers do not inherit the caller's guard.
    torch::NoGradGuard noGradHere;
    // Each thread starts its own rows at the bias (or 0): no separate pass over the output.
    if (b.defined()) {
      const float* bp = b.data_ptr<float>();
      for (std::int64_t u = u0; u < u1; ++u)
        std::copy_n(bp, cout, op + u * cout);
    } else {
      std::fill(op + u0 * cout, op + u1 * cout, 0.0f);
    }
    torch::Tensor gathered, product;
    for (const auto& e : map) {
      const torch::Tensor wk = w[e.offset];
      if (e.identity) {
        out.narrow(0, u0, u1 - u0).addmm_(x.narrow(0, u0, u1 - u0), wk);
        continue;
      }
      const std::int64_t* o = e.outRows.data_ptr<std::int64_t>();
      const std::int64_t* in = e.inRows.data_ptr<std::int64_t>();
      const std::int64_t n = e.outRows.numel();
      const std::int64_t p0 = std::lower_bound(o, o + n, u0) - o;
      const std::int64_t p1 = std::lower_bound(o + p0, o + n, u1) - o;
      const std::int64_t m = p1 - p0;
      if (m == 0) continue;
      if (!gathered.defined() || gathered.size(0) < m) {
        gathered = torch::empty({m, cin}, x.options());
        product = torch::empty({m, cout}, x.options());
      }
      float* g = gathered.data_ptr<float>();
      for (std::int64_t i = 0; i < m; ++i)
        std::copy_n(xp + in[p0 + i] * cin, cin, g + i * cin);
      torch::Tensor y = product.narrow(0, 0, m);
      at::mm_out(y, gathered.narrow(0, 0, m), wk);
      const float* yp = y.data_ptr<float>();
      for (std::int64_t i = 0; i < m; ++i) {
        float* dst = op + o[p0 + i] * cout;
        const float* src = yp + i * cout;
        for (std::int64_t c = 0; c < cout; ++c)
          dst[c] += src[c];
      }
    }
  });
  return out;
}

}  // namespace

torch::Tensor applyKernelMap(const torch::Tensor& feats, const torch::Tensor& weight,
                             const KernelMap& map, std::int64_t outRows,
                             const torch::Tensor& bias) {
  const bool grad =
      torch::GradMode::is_enabled() &&
      (feats.requires_grad() || weight.requires_grad() || (bias.defined() && bias.requires_grad()));
  if (!grad && feats.scalar_type() == torch::kFloat && weight.scalar_type() == torch::kFloat &&
      feats.device().is_cpu() && weight.device().is_cpu() &&
      (!bias.defined() || (bias.scalar_type() == torch::kFloat && bias.device().is_cpu())))
    return applyKernelMapNoGrad(feats, weight, bias, map, outRows);
  torch::Tensor out = torch::zeros({outRows, weight.size(2)}, feats.options());
  for (const auto& e : map) {
    const torch::Tensor w = weight[e.offset];
    if (e.identity) {
      out.add_(feats.mm(w));
    } else {
      // index_add (not index_put) so that rows hit by several offsets accumulate; in place on
      // the fresh buffer saves a copy per offset and autograd still routes the gradient.
      out.index_add_(0, e.outRows, feats.index_select(0, e.inRows).mm(w));
    }
  }
  return bias.defined() ? out + bias : out;
}

SparseTensor SparseConvolutionImpl::forward(const SparseTensor& input) {
  const auto& o = options_;
  if (input.channels() != o.inChannels)
    throw std::invalid_argument("gsnet: sparse conv expects " + std::to_string(o.inChannels) +
                                " channels, got " + std::to_string(input.channels()));
  CoordinateManager& mgr = *input.manager;
  SparseTensor out;
  out.manager = input.manager;
  const KernelMap* map = nullptr;
  if (o.stride == 1) {
    out.stride = input.stride;
    map = &mgr.submanifoldMap(input.stride, o.kernelSize);
  } else if (!o.transposed) {
    out.stride = input.stride * o.stride;
    map = &mgr.stridedMap(input.stride, o.stride);
  } else {
    if (input.stride % o.stride != 0)
      throw std::invalid_argument("gsnet: transposed conv below tensor stride 1");
    out.stride = input.stride / o.stride;
    map = &mgr.transposedMap(input.stride, o.stride);
  }
  out.coords = mgr.coordinates(out.stride);
  out.feats = applyKernelMap(input.feats, weight, *map, out.coords.size(0), bias);
  return out;
}

SparseBatchNormImpl::SparseBatchNormImpl(int channels, double momentum) {
  bn = register_module(
      "bn", torch::nn::BatchNorm1d(torch::nn::BatchNormOptions(channels).momentum(momentum)));
}

SparseTensor SparseBatchNormImpl::forward(const SparseTensor& input) {
  return input.withFeatures(bn->forward(input.feats));
}

SparseTensor sparseRelu(const SparseTensor& input) {
  return input.withFeatures(torch::relu(input.feats));
}

BasicBlockImpl::BasicBlockImpl(int inChannels, int outChannels, double momentum) {
  conv1 = register_module(
      "conv1", SparseConvolution(SparseConvOptions{inChannels, outChannels, 3, 1, false, false}));
  norm1 = register_module("norm1", SparseBatchNorm(outChannels, momentum));
  conv2 = register_module(
      "conv2", SparseConvolution(SparseConvOptions{outChannels, outChannels, 3, 1, false, false}));
  norm2 = register_module("norm2", SparseBatchNorm(outChannels, momentum));
  if (inChannels != outChannels) {
    downsampleConv = register_module(
        "downsample_conv",
        SparseConvolution(SparseConvOptions{inChannels, outChannels, 1, 1, false, false}));
    downsampleNorm = register_module("downsample_norm", SparseBatchNorm(outChannels, momentum));
  }
}

SparseTensor BasicBlockImpl::forward(const SparseTensor& input) {
  SparseTensor x = sparseRelu(norm1->forward(conv1->forward(input)));
  x = norm2->forward(conv2->forward(x));
  const torch::Tensor residual =
      downsampleConv ? downsampleNorm->forward(downsampleConv->forward(input)).feats : input.feats;
  return x.withFeatures(torch::relu(x.feats + residual));
}

}  // namespace graspscope::gsnet
