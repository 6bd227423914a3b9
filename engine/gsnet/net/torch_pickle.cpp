// graspscope: engine/gsnet/net/torch_pickle.cpp — torch.save archives without Python: the zip
// container through engine/gsnet/torch_zip, the pickle through engine/gsnet/python_pickle; only
// the tensors are LibTorch's.
#include "engine/gsnet/net/torch_pickle.h"

#include <ATen/ATen.h>

#include <array>
#include <cstring>
#include <fstream>
#include <functional>
#include <unordered_set>

#include "engine/gsnet/torch_zip.h"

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

}  // namespace

WeightFileKind weightFileKind(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw TorchSaveError(path + ": cannot open the file");
  std::array<char, 4> head{};
  in.read(head.data(), head.size());
  if (in.gcount() == 4 && std::memcmp(head.data(), "PK\x03\x04", 4) == 0) {
    const TorchZipArchive zip(path);
    WeightFileKind kind = WeightFileKind::Unknown;
    if (zip.has("constants.pkl"))
      kind = WeightFileKind::Graspscope;
    else if (zip.has("data.pkl"))
      kind = WeightFileKind::TorchSave;
    // torch::load opens graspscope's files with LibTorch's reader, which must not throw from
    // its constructor (torch_zip.h says why); torch.save files need the version record too.
    if (kind != WeightFileKind::Unknown) zip.checkLibTorchCanOpen();
    return kind;
  }
  // torch.save before 1.6 writes a pickle stream (protocol 2: 0x80 0x02) of a magic number.
  if (in.gcount() >= 2 && static_cast<unsigned char>(head[0]) == 0x80)
    return WeightFileKind::LegacyTorchSave;
  return WeightFileKind::Unknown;
}

namespace {

// data.pkl and the storages of the tensors it holds: the same layout in both kinds of file.
TorchSaveArchive readPickleAndStorages(const std::string& path) {
  auto opened = std::make_shared<const TorchZipArchive>(path);
  const TorchZipArchive& zip = *opened;
  if (zip.has("byteorder")) {
    const std::vector<char> order = zip.read("byteorder");
    if (std::string(order.begin(), order.end()).rfind("little", 0) != 0)
      throw TorchSaveError(path + ": saved on a big-endian machine, not supported");
  }
  TorchSaveArchive archive;
  archive.zip = opened;
  archive.root = unpickle(zip.read("data.pkl"), path);
  std::unordered_set<std::string> checked;
  const auto check = [&](const TensorRecord& r) {
    if (!checked.insert(r.storage).second) return;
    const std::string name = "data/" + r.storage;
    const ZipMember* member = zip.find(name);
    if (!member) throw TorchSaveError(path + ": the archive has no " + name);
    // Compared by division first: numel comes from the pickle, and numel × element size can
    // wrap around to the record's size (then at::empty would be asked for exabytes).
    const std::uint64_t bytes = member->size;
    const std::int64_t numel = r.storageNumel;
    const std::size_t element = elementSize(r.type);
    const bool fits = numel >= 0 && static_cast<std::uint64_t>(numel) <= bytes / element;
    const std::uint64_t want = fits ? static_cast<std::uint64_t>(numel) * element : 0;
    if (!fits || bytes != want)
      throw TorchSaveError(path + ": " + name + " holds " + std::to_string(bytes) +
                           " bytes, expected " + std::to_string(numel) + " elements of " +
                           std::to_string(element) + " bytes");
  };
  forEachTensor(*archive.root, check);
  return archive;
}

}  // namespace

TorchSaveArchive readTorchSave(const std::string& path) {
  switch (weightFileKind(path)) {
    case WeightFileKind::TorchSave:
      return readPickleAndStorages(path);
    case WeightFileKind::LegacyTorchSave:
      throw TorchSaveError(path +
                           ": torch.save's legacy format (before torch 1.6) is not supported; "
                           "re-save it with torch >= 1.6: torch.save(torch.load(f), f)");
    case WeightFileKind::Graspscope:
      throw TorchSaveError(path + ": a graspscope weight file, not a torch.save archive");
    case WeightFileKind::Unknown:
      break;
  }
  throw TorchSaveError(path + ": not a torch.save archive (no data.pkl in a zip file)");
}

TorchSaveArchive readClassifiedGraspscopeArchive(const std::string& path) {
  TorchSaveArchive archive = readPickleAndStorages(path);
  if (archive.root->kind != PyValue::Kind::Object)
    throw TorchSaveError(path + ": its data.pkl holds a " + archive.root->typeName() +
                         ", not a module");
  return archive;
}

at::Tensor TorchSaveArchive::tensor(const PyValue& value) const {
  if (value.kind != PyValue::Kind::Tensor || !zip)
    throw TorchSaveError("torch.save archive: a " + value.typeName() + " is not a tensor");
  const TensorRecord& r = value.tensorRecord;
  auto it = storages.find(r.storage);
  if (it == storages.end()) {
    // Its size was checked when the archive opened; the bytes are read (and CRC-checked) now.
    at::Tensor t = at::empty({r.storageNumel}, at::TensorOptions().dtype(scalarType(r.type)));
    zip->readInto("data/" + r.storage, static_cast<char*>(t.data_ptr()));
    it = storages.emplace(r.storage, std::move(t)).first;
  }
  if (r.empty) return at::empty(r.size, it->second.options());
  return it->second.as_strided(r.size, r.stride, r.offset);
}

at::Tensor TorchSaveArchive::shape(const PyValue& value) const {
  if (value.kind != PyValue::Kind::Tensor)
    throw TorchSaveError("torch.save archive: a " + value.typeName() + " is not a tensor");
  const TensorRecord& r = value.tensorRecord;
  return at::empty(r.size, at::TensorOptions().dtype(scalarType(r.type)).device(at::kMeta));
}

}  // namespace graspscope::gsnet
