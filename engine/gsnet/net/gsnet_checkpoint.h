// graspscope: engine/gsnet/net/gsnet_checkpoint.h — graspness_implementation's published
// checkpoints (train.py's torch.save of {'epoch', 'model_state_dict', 'optimizer_state_dict'})
// loaded into graspscope's GsnetNet.
#pragma once

#include <ATen/core/Tensor.h>

#include <string>
#include <utility>
#include <vector>

#include "engine/gsnet/net/gsnet_model.h"

namespace graspscope::gsnet {

/// A state dict in file order: (key, tensor).
using StateDict = std::vector<std::pair<std::string, at::Tensor>>;

/// How one reference entry becomes a graspscope parameter or buffer.
enum class KeyConversion {
  Same,       ///< same shape and layout (torch heads, BatchNorm entries)
  MeKernel,   ///< ME kernel (k³, in, out), offsets x-fastest → graspscope's z-fastest order
  MeKernel1,  ///< ME kernel_size 1 conv: (in, out) → (1, in, out)
  MeBias,     ///< ME conv bias (1, out) → (out)
};

/// One reference key and the graspscope name it fills.
struct KeyMapping {
  std::string reference;   ///< e.g. "backbone.block1.0.conv1.kernel"
  std::string graspscope;  ///< e.g. "backbone.block1.conv1.weight"
  KeyConversion conversion = KeyConversion::Same;
};

/// Every entry of the reference GraspNet's state_dict for a network of `config`'s widths, in
/// the reference's order (backbone, graspable, rotation, crop, swad).
std::vector<KeyMapping> referenceKeyMap(const GsnetConfig& config);

/// The permutation taking an ME kernel's offset order (x fastest: k = ix + K·iy + K²·iz) to
/// graspscope's (z fastest: k = (ix·K + iy)·K + iz): graspscope[k] = me[perm[k]].
std::vector<std::int64_t> meToGraspscopeOffsets(int kernelSize);

/// The widths of the network a reference state dict holds, read from the shapes of its
/// defining keys (conv0 kernel, each block's conv1, final, rotation.conv2, the first crop layer,
/// conv_swad). Throws GsnetFileError naming `path` and the key when one is missing or has a
/// shape graspscope cannot run (views ≠ 300, angle × depth bins ≠ 48).
GsnetConfig referenceConfig(const StateDict& state, const std::string& path);

/// Copies a reference state dict into `net` (whose widths must be referenceConfig's). Throws
/// GsnetFileError naming the key on a missing or unexpected key or a shape mismatch.
void loadReferenceState(GsnetNet& net, const StateDict& state, const std::string& path);

/// A reference checkpoint as read from disk.
struct ReferenceCheckpoint {
  StateDict state;  ///< model_state_dict (or the whole file when it is a bare state dict)
  int epoch = 0;    ///< the 'epoch' entry (train.py stores epochs done), 0 when absent
};
/// Reads a torch.save checkpoint; throws GsnetFileError naming the file when it cannot be
/// read or holds no state dict.
/// `shapesOnly`: the tensors are shapes without data (LibTorch's meta device), so a caller that
/// needs only the widths (readGsnetConfig) reads the pickle and no weight.
ReferenceCheckpoint readReferenceCheckpoint(const std::string& path, bool shapesOnly = false);

/// readReferenceCheckpoint + referenceConfig + loadReferenceState, in eval mode.
GsnetNet loadReferenceCheckpoint(const std::string& path, int* epoch = nullptr);

}  // namespace graspscope::gsnet
