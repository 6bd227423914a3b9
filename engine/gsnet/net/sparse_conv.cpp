// graspscope: engine/gsnet/net/sparse_conv.cpp — sparse convolution, batch norm and BasicBlock.
#include "engine/gsnet/net/sparse_conv.h"

#include <torch/torch.h>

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

torch::Tensor applyKernelMap(const torch::Tensor& feats, const torch::Tensor& weight,
                             const KernelMap& map, std::int64_t outRows) {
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
  return out;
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
  out.feats = applyKernelMap(input.feats, weight, *map, out.coords.size(0));
  if (bias.defined()) out.feats = out.feats + bias;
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
