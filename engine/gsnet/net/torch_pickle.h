// graspscope: engine/gsnet/net/torch_pickle.h — reading a Python `torch.save` archive without
// Python: the zip container (torch ≥ 1.6, engine/gsnet/torch_zip) and its pickle
// (engine/gsnet/python_pickle). Storages are read when a tensor is first asked for, so reading
// a file's config touches only the config's bytes.
#pragma once

#include <ATen/core/Tensor.h>

#include <map>
#include <memory>
#include <string>

#include "engine/gsnet/python_pickle.h"

namespace graspscope::gsnet {

class TorchZipArchive;

/// A torch.save archive: the unpickled object, and the storages its tensors view. Every
/// storage's record is checked against the zip directory when the archive opens (present, and
/// of the size the pickle says); its bytes are read, and checked against their CRC-32, the
/// first time a tensor views it.
struct TorchSaveArchive {
  PyRef root;
  /// The tensor of a Tensor value of `root` (a view of its storage, or an empty tensor).
  /// Throws TorchSaveError naming the file when the storage's bytes fail their check.
  at::Tensor tensor(const PyValue& value) const;
  /// The same tensor's shape and type without its data (a meta tensor): reads no byte.
  at::Tensor shape(const PyValue& value) const;

  std::shared_ptr<const TorchZipArchive> zip;
  mutable std::map<std::string, at::Tensor> storages;  ///< read so far, by key (tensors share)
};

/// Reads a torch.save zip archive (torch ≥ 1.6, the default since then): unpickles data.pkl
/// and loads every tensor's storage from data/<key>. Throws TorchSaveError naming `path` when
/// the file is missing, truncated, the legacy pre-1.6 format, or not a torch.save archive.
TorchSaveArchive readTorchSave(const std::string& path);

/// Reads graspscope's own weight file (a torch::serialize archive: a TorchScript module whose
/// attributes are tensors and nested modules) the same way, without LibTorch's TorchScript
/// importer, which crashes on some damaged files (found by fuzz_weights). `root` is the module
/// object; its entries are its attributes. For a file weightFileKind() already called
/// Graspscope (the zip is not classified again). Throws TorchSaveError naming `path`.
TorchSaveArchive readClassifiedGraspscopeArchive(const std::string& path);

/// What kind of weight file `path` is, from its first bytes and zip records.
enum class WeightFileKind {
  Graspscope,  ///< torch::serialize::OutputArchive (a TorchScript-style zip with constants.pkl)
  TorchSave,   ///< Python torch.save zip archive (data.pkl without constants.pkl)
  LegacyTorchSave,  ///< torch.save before 1.6 (a bare pickle stream), not supported
  Unknown,          ///< not a zip archive, or a zip of something else
};
/// Throws TorchSaveError when the file cannot be opened.
WeightFileKind weightFileKind(const std::string& path);

}  // namespace graspscope::gsnet
