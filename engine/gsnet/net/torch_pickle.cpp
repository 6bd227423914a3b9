// graspscope: engine/gsnet/net/torch_pickle.cpp — torch.save archives without Python: the zip
// container through LibTorch's PyTorchStreamReader, the pickle through engine/gsnet/python_pickle.
#include "engine/gsnet/net/torch_pickle.h"

#include <ATen/ATen.h>
#include <c10/util/Exception.h>
#include <caffe2/serialize/inline_container.h>

#include <array>
#include <cstring>
#include <fstream>
#include <functional>
#include <unordered_set>

namespace graspscope::gsnet {
namespace {

at::ScalarType scalarType(StorageType type) {
  switch (type) {
    case StorageType::Float:
      return at::kFloat;
    case StorageType::Double:
      return at::kDouble;
    case StorageType::Half:
      return at::kHalf;
    case StorageType::BFloat16:
      return at::kBFloat16;
    case StorageType::Long:
      return at::kLong;
    case StorageType::Int:
      return at::kInt;
    case StorageType::Short:
      return at::kShort;
    case StorageType::Char:
      return at::kChar;
    case StorageType::Byte:
      return at::kByte;
    case StorageType::Bool:
      return at::kBool;
  }
  return at::kByte;
}

// Every Tensor value under `root` (the unpickler refuses cycles; shared nodes are visited once).
void forEachTensor(const PyValue& root, const std::function<void(const TensorRecord&)>& visit) {
  std::vector<const PyValue*> todo{&root};
  std::unordered_set<const PyValue*> seen;
  while (!todo.empty()) {
    const PyValue* v = todo.back();
    todo.pop_back();
    if (!seen.insert(v).second) continue;
    if (v->kind == PyValue::Kind::Tensor) visit(v->tensorRecord);
    for (const PyRef& item : v->items)
      todo.push_back(item.get());
    for (const auto& [key, value] : v->entries) {
      todo.push_back(key.get());
      todo.push_back(value.get());
    }
  }
}

// c10::Error's message without its C++ backtrace, first line only.
std::string shortReason(const c10::Error& e) {
  std::string s = e.what_without_backtrace();
  const auto nl = s.find('\n');
  if (nl != std::string::npos) s.resize(nl);
  return s.substr(0, 200);
}

std::unique_ptr<caffe2::serialize::PyTorchStreamReader> openZip(const std::string& path) {
  try {
    return std::make_unique<caffe2::serialize::PyTorchStreamReader>(path);
  } catch (const c10::Error& e) {
    throw TorchSaveError(path + ": not a complete zip archive, truncated or damaged (" +
                         shortReason(e) + ")");
  }
}

std::vector<char> readRecord(caffe2::serialize::PyTorchStreamReader& zip, const std::string& name,
                             const std::string& path) {
  try {
    auto [ptr, size] = zip.getRecord(name);
    const char* p = static_cast<const char*>(ptr.get());
    return std::vector<char>(p, p + size);
  } catch (const c10::Error& e) {
    throw TorchSaveError(path + ": cannot read the archive's " + name + " (" + shortReason(e) +
                         ")");
  }
}

}  // namespace

WeightFileKind weightFileKind(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw TorchSaveError(path + ": cannot open the file");
  std::array<char, 4> head{};
  in.read(head.data(), head.size());
  if (in.gcount() == 4 && std::memcmp(head.data(), "PK\x03\x04", 4) == 0) {
    auto zip = openZip(path);
    if (zip->hasRecord("constants.pkl")) return WeightFileKind::Graspscope;
    if (zip->hasRecord("data.pkl")) return WeightFileKind::TorchSave;
    return WeightFileKind::Unknown;
  }
  // torch.save before 1.6 writes a pickle stream (protocol 2: 0x80 0x02) of a magic number.
  if (in.gcount() >= 2 && static_cast<unsigned char>(head[0]) == 0x80)
    return WeightFileKind::LegacyTorchSave;
  return WeightFileKind::Unknown;
}

TorchSaveArchive readTorchSave(const std::string& path) {
  switch (weightFileKind(path)) {
    case WeightFileKind::TorchSave:
      break;
    case WeightFileKind::LegacyTorchSave:
      throw TorchSaveError(path +
                           ": torch.save's legacy format (before torch 1.6) is not supported; "
                           "re-save it with torch >= 1.6: torch.save(torch.load(f), f)");
    case WeightFileKind::Graspscope:
      throw TorchSaveError(path + ": a graspscope weight file, not a torch.save archive");
    case WeightFileKind::Unknown:
      throw TorchSaveError(path + ": not a torch.save archive (no data.pkl in a zip file)");
  }
  auto zip = openZip(path);
  if (zip->hasRecord("byteorder")) {
    const std::vector<char> order = readRecord(*zip, "byteorder", path);
    if (std::string(order.begin(), order.end()).rfind("little", 0) != 0)
      throw TorchSaveError(path + ": saved on a big-endian machine, not supported");
  }
  TorchSaveArchive archive;
  archive.root = unpickle(readRecord(*zip, "data.pkl", path), path);
  const auto load = [&](const TensorRecord& r) {
    if (archive.storages.count(r.storage) != 0) return;
    const std::string name = "data/" + r.storage;
    if (!zip->hasRecord(name)) throw TorchSaveError(path + ": the archive has no " + name);
    const std::vector<char> raw = readRecord(*zip, name, path);
    // Compared by division first: numel comes from the pickle, and numel × element size can
    // wrap around to the record's size (then at::empty would be asked for exabytes).
    const std::int64_t numel = r.storageNumel;
    const at::ScalarType dtype = scalarType(r.type);
    const std::size_t element = elementSize(r.type);
    const bool fits = numel >= 0 && static_cast<std::uint64_t>(numel) <= raw.size() / element;
    const std::size_t want = fits ? static_cast<std::size_t>(numel) * element : 0;
    if (!fits || raw.size() != want)
      throw TorchSaveError(path + ": " + name + " holds " + std::to_string(raw.size()) +
                           " bytes, expected " + std::to_string(numel) + " elements of " +
                           std::to_string(element) + " bytes");
    at::Tensor t = at::empty({numel}, at::TensorOptions().dtype(dtype));
    if (want > 0) std::memcpy(t.data_ptr(), raw.data(), want);
    archive.storages[r.storage] = t;
  };
  forEachTensor(*archive.root, load);
  return archive;
}

at::Tensor TorchSaveArchive::tensor(const PyValue& value) const {
  const TensorRecord& r = value.tensorRecord;
  const auto it = storages.find(r.storage);
  if (value.kind != PyValue::Kind::Tensor || it == storages.end())
    throw TorchSaveError("torch.save archive: a " + value.typeName() + " is not a loaded tensor");
  if (r.empty) return at::empty(r.size, it->second.options());
  return it->second.as_strided(r.size, r.stride, r.offset);
}

}  // namespace graspscope::gsnet
