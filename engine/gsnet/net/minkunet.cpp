// graspscope: engine/gsnet/net/minkunet.cpp — GSNet's sparse U-Net backbone MinkUNet14D.
#include "engine/gsnet/net/minkunet.h"

#include <torch/torch.h>

#include <stdexcept>

namespace graspscope::gsnet {
namespace {

SparseConvOptions conv(int in, int out, int kernel, int stride = 1, bool transposed = false) {
  return SparseConvOptions{in, out, kernel, stride, transposed, false};
}

}  // namespace

MinkUNet14DImpl::ConvBn MinkUNet14DImpl::convBn(const std::string& name,
                                                SparseConvOptions options) {
  ConvBn layer;
  layer.conv = register_module(name, SparseConvolution(options));
  layer.bn = register_module(name + "_bn", SparseBatchNorm(options.outChannels, 0.1));
  return layer;
}

SparseTensor MinkUNet14DImpl::apply(ConvBn& layer, const SparseTensor& x) {
  return sparseRelu(layer.bn->forward(layer.conv->forward(x)));
}

MinkUNet14DImpl::MinkUNet14DImpl(const MinkUNetConfig& config) : config_(config) {
  const auto& p = config_.planes;
  const int init = config_.initDim;
  for (int w : p)
    if (w < 1) throw std::invalid_argument("gsnet: MinkUNet widths must be positive");
  if (init < 1 || config_.inChannels < 1 || config_.outChannels < 1)
    throw std::invalid_argument("gsnet: MinkUNet widths must be positive");
  // Registration order fixes the parameter order of saved archives; keep it.
  conv0p1s1_ = convBn("conv0p1s1", conv(config_.inChannels, init, 5));
  conv1p1s2_ = convBn("conv1p1s2", conv(init, init, 2, 2));
  block1_ = register_module("block1", BasicBlock(init, p[0]));
  conv2p2s2_ = convBn("conv2p2s2", conv(p[0], p[0], 2, 2));
  block2_ = register_module("block2", BasicBlock(p[0], p[1]));
  conv3p4s2_ = convBn("conv3p4s2", conv(p[1], p[1], 2, 2));
  block3_ = register_module("block3", BasicBlock(p[1], p[2]));
  conv4p8s2_ = convBn("conv4p8s2", conv(p[2], p[2], 2, 2));
  block4_ = register_module("block4", BasicBlock(p[2], p[3]));
  convtr4p16s2_ = convBn("convtr4p16s2", conv(p[3], p[4], 2, 2, true));
  block5_ = register_module("block5", BasicBlock(p[4] + p[2], p[4]));
  convtr5p8s2_ = convBn("convtr5p8s2", conv(p[4], p[5], 2, 2, true));
  block6_ = register_module("block6", BasicBlock(p[5] + p[1], p[5]));
  convtr6p4s2_ = convBn("convtr6p4s2", conv(p[5], p[6], 2, 2, true));
  block7_ = register_module("block7", BasicBlock(p[6] + p[0], p[6]));
  convtr7p2s2_ = convBn("convtr7p2s2", conv(p[6], p[7], 2, 2, true));
  block8_ = register_module("block8", BasicBlock(p[7] + init, p[7]));
  final_ = register_module(
      "final", SparseConvolution(SparseConvOptions{p[7], config_.outChannels, 1, 1, false, true}));
}

SparseTensor MinkUNet14DImpl::forward(const SparseTensor& input) {
  if (input.stride != 1) throw std::invalid_argument("gsnet: MinkUNet input must be at stride 1");
  const SparseTensor p1 = apply(conv0p1s1_, input);
  const SparseTensor b1 = block1_->forward(apply(conv1p1s2_, p1));
  const SparseTensor b2 = block2_->forward(apply(conv2p2s2_, b1));
  const SparseTensor b3 = block3_->forward(apply(conv3p4s2_, b2));
  SparseTensor x = block4_->forward(apply(conv4p8s2_, b3));
  // Decoder: the transposed conv lands on the cached encoder set, so the skip concat is
  // row-aligned. ME.cat(out, skip) puts the upsampled features first.
  x = block5_->forward(sparseCat(apply(convtr4p16s2_, x), b3));
  x = block6_->forward(sparseCat(apply(convtr5p8s2_, x), b2));
  x = block7_->forward(sparseCat(apply(convtr6p4s2_, x), b1));
  x = block8_->forward(sparseCat(apply(convtr7p2s2_, x), p1));
  return final_->forward(x);
}

}  // namespace graspscope::gsnet
