// graspscope: engine/gsnet/net/minkunet.h — GSNet's sparse U-Net backbone MinkUNet14D.
#pragma once

#include <array>
#include <string>

#include "engine/gsnet/net/sparse_conv.h"

namespace graspscope::gsnet {

/// Widths of MinkUNet14D (one BasicBlock per stage).
struct MinkUNetConfig {
  int inChannels = 3;
  int initDim = 32;  ///< INIT_DIM: conv0 output and the first strided convs
  std::array<int, 8> planes{32, 64, 128, 256, 192, 192, 192, 192};  ///< PLANES
  int outChannels = 512;  ///< final k1 conv = seed feature dim

  /// The paper's widths: 32 / (32, 64, 128, 256, 192, 192, 192, 192) / 512.
  static MinkUNetConfig paper() { return {}; }
  /// All widths / 4 and 128 out channels: for tests and a small shipped model.
  static MinkUNetConfig small() { return {3, 8, {8, 16, 32, 64, 48, 48, 48, 48}, 128}; }
  bool operator==(const MinkUNetConfig&) const = default;
};

/// MinkUNet14D(in, out, D=3) of GSNet (§6.3): encoder conv0 k5 → 4 × (k2 s2 conv + block),
/// decoder 4 × (k2 s2 transposed conv + concat skip + block), final k1 conv with bias.
/// Every conv except `final` is bias-free and followed by BN (momentum 0.1) + ReLU.
class MinkUNet14DImpl : public torch::nn::Module {
 public:
  explicit MinkUNet14DImpl(const MinkUNetConfig& config = MinkUNetConfig::paper());
  /// input at tensor stride 1 → features (N, outChannels) on the same coordinate rows.
  SparseTensor forward(const SparseTensor& input);
  const MinkUNetConfig& config() const { return config_; }

 private:
  struct ConvBn {
    SparseConvolution conv{nullptr};
    SparseBatchNorm bn{nullptr};
  };
  ConvBn convBn(const std::string& name, SparseConvOptions options);
  static SparseTensor apply(ConvBn& layer, const SparseTensor& x);

  MinkUNetConfig config_;
  ConvBn conv0p1s1_, conv1p1s2_, conv2p2s2_, conv3p4s2_, conv4p8s2_;
  ConvBn convtr4p16s2_, convtr5p8s2_, convtr6p4s2_, convtr7p2s2_;
  BasicBlock block1_{nullptr}, block2_{nullptr}, block3_{nullptr}, block4_{nullptr};
  BasicBlock block5_{nullptr}, block6_{nullptr}, block7_{nullptr}, block8_{nullptr};
  SparseConvolution final_{nullptr};
};
TORCH_MODULE(MinkUNet14D);

}  // namespace graspscope::gsnet
