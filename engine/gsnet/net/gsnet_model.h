// graspscope: engine/gsnet/net/gsnet_model.h — the whole GSNet network and its weight files.
#pragma once

#include <stdexcept>
#include <string>

#include "engine/gsnet/net/gsnet_heads.h"
#include "engine/gsnet/net/minkunet.h"

namespace graspscope::gsnet {

/// Every width of the network; stored in weight files and checked on load.
struct GsnetConfig {
  MinkUNetConfig backbone;  ///< backbone.outChannels = seed feature dim (512)
  int numView = 300;
  int cropDim = 256;  ///< CloudCrop / SWADNet width
  int numAngle = 12;
  int numDepth = 4;
  double cylinderRadius = 0.05;

  /// The paper's network.
  static GsnetConfig paper() { return {}; }
  /// Widths / 4 (backbone out 128, crop 64): tests and a small shipped model.
  static GsnetConfig small() { return {MinkUNetConfig::small(), 300, 64, 12, 4, 0.05}; }
  int seedDim() const { return backbone.outChannels; }
  bool operator==(const GsnetConfig&) const = default;
  /// "" when equal, else "initDim 32 vs 8; ..." naming every differing field (this vs other).
  std::string describeMismatch(const GsnetConfig& other) const;
};

/// Stage-1 output: per-point features and the graspable head.
struct PointFeatures {
  /// (B, seedDim, N): voxel features gathered by quantize2original (undefined when encode()
  /// was asked not to build them).
  torch::Tensor features;
  torch::Tensor voxelFeatures;  ///< (V, seedDim): the backbone's output, one row per voxel
  torch::Tensor objectness;     ///< (B,2,N)
  torch::Tensor graspness;      ///< (B,N)
};

/// GSNet as three stages around the torch-free steps done elsewhere (graspable selection +
/// FPS after encode, view rotations + cylinder grouping after approach).
class GsnetNetImpl : public torch::nn::Module {
 public:
  explicit GsnetNetImpl(const GsnetConfig& config = GsnetConfig::paper());

  /// Backbone + GraspableNet. input: sparse voxels at stride 1 (features (V, inChannels));
  /// quantize2original (B·N,) int64 maps each of the B·N points (batch-major) to its voxel row.
  /// The graspable head runs per voxel (identical inputs give identical outputs) and is then
  /// gathered per point; with pointFeatures false the (B, C, N) features are not materialised
  /// (inference gathers only the seeds' rows from voxelFeatures).
  PointFeatures encode(const SparseTensor& input, const torch::Tensor& quantize2original,
                       std::int64_t batch, std::int64_t numPoints, bool pointFeatures = true);
  /// ApproachNet on the seed features (B, seedDim, M); .seedFeatures carries the residual.
  ApproachOutput approach(const torch::Tensor& seedFeatures);
  /// CloudCrop + SWADNet: seedXyz (B,M,3), seedFeatures after approach(), group indices
  /// (B,M,K) int64, rotations (B,M,3,3).
  SwadOutput grasp(const torch::Tensor& seedXyz, const torch::Tensor& seedFeatures,
                   const torch::Tensor& groupIndices, const torch::Tensor& rotations);

  const GsnetConfig& config() const { return config_; }

  MinkUNet14D backbone{nullptr};
  GraspableNet graspable{nullptr};
  ApproachNet rotation{nullptr};
  CloudCrop crop{nullptr};
  SWADNet swad{nullptr};

 private:
  GsnetConfig config_;
};
TORCH_MODULE(GsnetNet);

/// A weight file that cannot be used: unreadable, not a graspscope GSNet file, or made for
/// other widths. what() names the file and the problem.
class GsnetFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Writes the config header and all parameters and buffers (BN running statistics included).
void saveGsnet(GsnetNet& net, const std::string& path);
/// Reads only the config header of a weight file. Weight files are graspscope's own format
/// (saveGsnet) or a torch.save checkpoint of graspness_implementation (gsnet_checkpoint.h),
/// told apart by their contents; for the latter the widths come from the tensor shapes.
GsnetConfig readGsnetConfig(const std::string& path);
/// Loads weights into `net`; throws GsnetFileError when the file's widths differ from net's.
void loadGsnetWeights(GsnetNet& net, const std::string& path);
/// The epoch count a graspscope weight file records (0 when it has none, as saveGsnet's);
/// throws GsnetFileError when the record is not one integer.
int readGsnetEpochs(const std::string& path);
/// Builds a network with the file's config and loads its weights (either format).
/// The file is classified once and read once (torch.save checkpoints as loadReferenceCheckpoint
/// reads them); `epochs`, when given, gets the epochs trained (0 when unknown).
GsnetNet loadGsnet(const std::string& path, int* epochs = nullptr);

}  // namespace graspscope::gsnet
