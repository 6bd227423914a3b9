// graspscope: engine/gsnet/python_pickle.h — the pickle inside a Python `torch.save` archive,
// read without Python and without LibTorch (so that it builds with clang for its fuzzer): dicts,
// OrderedDicts, lists, tuples, scalars, strings, and tensors as views of named storages.
// engine/gsnet/net/torch_pickle reads the zip container and turns the views into tensors.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace graspscope::gsnet {

/// Element types of torch storages (torch.FloatStorage, ...; UntypedStorage reads as Byte).
enum class StorageType { Float, Double, Half, BFloat16, Long, Int, Short, Char, Byte, Bool };
/// Bytes per element.
std::size_t elementSize(StorageType type);

/// A tensor of a checkpoint before its bytes are read: a strided view of storage `storage`
/// (the archive's data/<storage> record of storageNumel elements). The view lies inside the
/// storage (checked while unpickling) unless it is empty (a zero in `size`).
struct TensorRecord {
  std::string storage;
  StorageType type = StorageType::Float;
  std::int64_t storageNumel = 0, offset = 0;
  std::vector<std::int64_t> size, stride;
  bool empty = false;
};

/// A torch.save file that cannot be read; what() names the file and the problem.
class TorchSaveError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One unpickled Python value. Containers hold shared nodes because a pickle's memo shares
/// them (a list memoised before its APPENDs is the same list afterwards).
struct PyValue {
  enum class Kind {
    None,
    Bool,
    Int,
    Float,
    String,  ///< str or bytes
    Tuple,
    List,     ///< list, set and frozenset
    Dict,     ///< dict and collections.OrderedDict (insertion order kept)
    Global,   ///< a class or function reference: text = "module.name"
    Storage,  ///< a persistent storage reference (BINPERSID): text = key, integer = numel
    Tensor,   ///< torch._utils._rebuild_tensor_v2 of a storage: tensorRecord
    Object,   ///< anything else built by REDUCE / NEWOBJ: text = the callable's name
  };
  Kind kind = Kind::None;
  bool boolean = false;
  std::int64_t integer = 0;
  double real = 0;
  std::string text;
  std::vector<std::shared_ptr<PyValue>> items;  ///< Tuple, List; Storage: the id tuple's items
  /// Dict; Object: its BUILD state when that is a dict (a TorchScript module's attributes)
  std::vector<std::pair<std::shared_ptr<PyValue>, std::shared_ptr<PyValue>>> entries;
  StorageType storageType = StorageType::Float;  ///< Storage: its element type
  TensorRecord tensorRecord;                     ///< Tensor: the view of its storage

  /// The dict (or object state) entry whose key is the string `key`, or null.
  std::shared_ptr<const PyValue> find(const std::string& key) const;
  /// "dict", "tensor", "int", ...: for messages.
  std::string typeName() const;
};
using PyRef = std::shared_ptr<PyValue>;

/// Unpickles `data` (pickle protocols 0–5 as far as torch.save uses them). `source` names the
/// data in messages. Throws TorchSaveError on a malformed or truncated pickle, one that refers
/// to itself, or a tensor view outside its storage.
PyRef unpickle(const std::vector<char>& data, const std::string& source);

}  // namespace graspscope::gsnet
