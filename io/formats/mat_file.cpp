// graspscope: io/formats/mat_file.cpp
#include "io/formats/mat_file.h"

#include <matio.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <vector>

#include "engine/core/error.h"
#include "io/formats/atomic_file.h"

namespace graspscope::io {
namespace {

template <class T>
void copyAs(const matvar_t* var, std::size_t n, std::vector<double>& out) {
  const T* p = static_cast<const T*>(var->data);
  out.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    out[i] = static_cast<double>(p[i]);
}

MatClass classOf(matio_classes c) {
  switch (c) {
    case MAT_C_DOUBLE:
      return MatClass::Double;
    case MAT_C_SINGLE:
      return MatClass::Single;
    case MAT_C_INT32:
      return MatClass::Int32;
    case MAT_C_INT64:
      return MatClass::Int64;
    case MAT_C_UINT8:
      return MatClass::UInt8;
    case MAT_C_UINT16:
      return MatClass::UInt16;
    default:
      return MatClass::Other;
  }
}

const char* className(MatClass c) {
  switch (c) {
    case MatClass::Double:
      return "double";
    case MatClass::Single:
      return "single";
    case MatClass::Int32:
      return "int32";
    case MatClass::Int64:
      return "int64";
    case MatClass::UInt8:
      return "uint8";
    case MatClass::UInt16:
      return "uint16";
    default:
      return "other";
  }
}

// matio reads the sizes of a variable's first sub-elements (array flags, dimensions, name) and
// allocates them before comparing them with the variable's own size: a 346-byte file asked for
// gigabytes (found by fuzz_mat, as a timeout). Level-5 files' uncompressed elements are walked
// here first; compressed variables are bounded by checkDeclaredSize after matio inflates them.
void checkLevel5Tags(const std::string& path) {
  const std::vector<std::uint8_t> b = readFileBytes(path);
  // Without the 128-byte header of MATLAB 5 and later, matio tries level 4, whose reader clears
  // a buffer sized by the header alone (a 272-byte file took seconds: a fuzz_mat timeout).
  // GraspNet's meta.mat files and graspscope's are level 5, so level 4 is refused.
  const bool little = b.size() >= 128 && b[126] == 'I' && b[127] == 'M';
  const bool big = b.size() >= 128 && b[126] == 'M' && b[127] == 'I';
  if (!little && !big)
    throw Error(path,
                "is not a readable MATLAB .mat file (no MATLAB 5 header; level-4 files "
                "are not read)");
  const auto u32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i)
      v |= std::uint32_t{b[at + (little ? i : 3 - i)]} << (8 * i);
    return v;
  };
  if ((little ? b[124] | (b[125] << 8) : (b[124] << 8) | b[125]) != 0x0100) return;  // v7.3: HDF5
  const auto damaged = [&](std::size_t at, std::uint32_t bytes) {
    throw Error(path, "a data element at byte " + std::to_string(at) + " declares " +
                          std::to_string(bytes) +
                          " bytes, more than it or the file holds: the "
                          "file is damaged");
  };
  for (std::size_t pos = 128; pos + 8 <= b.size();) {
    const std::uint32_t type = u32(pos), bytes = u32(pos + 4);
    if (type >> 16) {  // a small element: its data sit in the tag's last four bytes
      pos += 8;
      continue;
    }
    if (bytes > b.size() - pos - 8) damaged(pos, bytes);
    const std::size_t end = pos + 8 + bytes;
    // A variable holds at least its array flags (16 bytes), dimensions (16) and a name tag
    // (8): matio reads those tags past a shorter variable's end, and took text after an
    // 8-byte variable for a 1.8 GB name (fuzz_mat, out of memory).
    if (type == 14 && bytes < 40)
      throw Error(path, "the variable at byte " + std::to_string(pos) + " is " +
                            std::to_string(bytes) +
                            " bytes long, too short for its array flags, dimensions and "
                            "name: the file is damaged");
    // miMATRIX: it starts with its array flags (miUINT32, 8 bytes, as MATLAB and matio write
    // them), and every sub-element (dimensions, name, data, nested arrays) fits inside it.
    if (type == 14 && bytes >= 16 && (u32(pos + 8) != 6 || u32(pos + 12) != 8))
      throw Error(path, "the variable at byte " + std::to_string(pos) +
                            " has damaged array flags: the file is damaged");
    // Then its dimensions (miINT32) and its name (miINT8, or a small element of it), as MATLAB,
    // scipy and matio write them: matio reads whatever follows the dimensions as the name tag,
    // so a damaged dimensions type made it take a dimension for a 1.6 GB name (fuzz_mat).
    if (type == 14 && bytes >= 24) {
      const std::uint32_t dimBytes = u32(pos + 28);
      const std::size_t name = pos + 32 + ((std::size_t{dimBytes} + 7) & ~std::size_t{7});
      const std::uint32_t nameType = name + 8 <= end ? u32(name) : 0;
      if (u32(pos + 24) != 5 || dimBytes < 8 || dimBytes > bytes ||
          (name + 8 <= end && (nameType >> 16 ? (nameType & 0xffff) != 1 : nameType != 1)))
        throw Error(path, "the variable at byte " + std::to_string(pos) +
                              " has damaged dimensions or name tags: the file is damaged");
    }
    // A cell, struct, object or function-handle array: matio allocates a pointer per element
    // from the dimensions alone (a 776-byte cell array asked for 363 GB, a function handle
    // 18 PB: fuzz_mat), but every element is a nested variable of at least one 8-byte tag
    // inside this one.
    const std::uint32_t arrayClass = bytes >= 16 ? u32(pos + 16) & 0xff : 0;
    const bool nested = arrayClass == 1 || arrayClass == 2 || arrayClass == 3 || arrayClass == 16;
    if (type == 14 && nested && bytes >= 32 && u32(pos + 24) == 5) {
      const std::uint32_t dimBytes = u32(pos + 28);
      std::uint64_t elements = 1;
      for (std::size_t d = 0; d + 4 <= dimBytes && pos + 32 + d + 4 <= end; d += 4) {
        elements *= u32(pos + 32 + d);
        if (elements > bytes / 8)
          throw Error(path, "the cell, struct or function array at byte " + std::to_string(pos) +
                                " declares more elements than its " + std::to_string(bytes) +
                                " bytes can hold: the file is damaged");
      }
    }
    if (type == 14)
      for (std::size_t sub = pos + 8; sub < end;) {
        // matio reads a whole tag even where its variable ends inside it (a 23-byte variable
        // cut its dimensions tag, whose byte count then asked for 8 GB: fuzz_mat).
        if (end - sub < 8)
          throw Error(path, "the variable at byte " + std::to_string(pos) +
                                " ends inside the tag at byte " + std::to_string(sub) +
                                ": the file is damaged");
        const std::uint32_t subType = u32(sub), subBytes = u32(sub + 4);
        if (subType >> 16) {
          sub += 8;
          continue;
        }
        if (subBytes > end - sub - 8) damaged(sub, subBytes);
        sub += 8 + ((std::size_t{subBytes} + 7) & ~std::size_t{7});
      }
    pos = end;
  }
}

}  // namespace

std::string MatArray::describe() const {
  std::string s;
  for (std::size_t i = 0; i < dims.size(); ++i)
    s += (i ? "x" : "") + std::to_string(dims[i]);
  return s + " " + className(storedAs);
}

struct MatFile::Impl {
  mat_t* mat = nullptr;
};

MatFile::MatFile(const std::string& path) : path_(path), impl_(std::make_unique<Impl>()) {
  requireFile(path);
  checkLevel5Tags(path);
  impl_->mat = Mat_Open(path.c_str(), MAT_ACC_RDONLY);
  if (!impl_->mat) throw Error(path, "is not a readable MATLAB .mat file");
}

MatFile::~MatFile() {
  if (impl_->mat) Mat_Close(impl_->mat);
}

namespace {
/// Bytes per element of a numeric class (0: not a plain numeric array).
std::uint64_t classBytes(matio_classes c) {
  switch (c) {
    case MAT_C_DOUBLE:
    case MAT_C_INT64:
    case MAT_C_UINT64:
      return 8;
    case MAT_C_SINGLE:
    case MAT_C_INT32:
    case MAT_C_UINT32:
      return 4;
    case MAT_C_INT16:
    case MAT_C_UINT16:
      return 2;
    case MAT_C_INT8:
    case MAT_C_UINT8:
      return 1;
    default:
      return 0;
  }
}
}  // namespace

// matio allocates a variable's data from the dimensions in its header before reading it, so
// a damaged file declaring 10^12 elements ends in bad_alloc (found by the meta.mat fuzzer).
// The data must come from the file: at most its size, or ~1100x it for zlib-compressed data.
void MatFile::checkDeclaredSize(const std::string& name) const {
  matvar_t* info = Mat_VarReadInfo(impl_->mat, name.c_str());
  if (!info) return;  // get() reports the missing variable
  const std::uint64_t element = classBytes(info->class_type);
  std::uint64_t count = 1;
  bool overflow = false;
  std::string dims;
  for (int i = 0; i < info->rank; ++i) {
    const auto d = static_cast<std::uint64_t>(info->dims[i]);
    dims += (i ? "x" : "") + std::to_string(d);
    if (d != 0 && count > (std::uint64_t{1} << 56) / d) overflow = true;
    count = overflow ? count : count * d;
  }
  const bool compressed = info->compression != MAT_COMPRESSION_NONE;
  Mat_VarFree(info);
  if (element == 0) return;
  std::error_code ec;
  const std::uint64_t fileBytes = std::filesystem::file_size(path_, ec);
  const std::uint64_t most = compressed ? fileBytes * 1100 + 4096 : fileBytes;
  if (overflow || count * element > most)
    throw Error(path_, "variable '" + name + "' declares dimensions " + dims +
                           ", more data than the file holds: the file is damaged");
}

bool MatFile::has(const std::string& name) const {
  matvar_t* info = Mat_VarReadInfo(impl_->mat, name.c_str());
  const bool found = info != nullptr;
  if (info) Mat_VarFree(info);
  return found;
}

MatArray MatFile::get(const std::string& name) const {
  checkDeclaredSize(name);
  matvar_t* var = Mat_VarRead(impl_->mat, name.c_str());
  if (!var) throw Error(path_, "has no variable '" + name + "'");
  MatArray a;
  a.storedAs = classOf(var->class_type);
  for (int i = 0; i < var->rank; ++i)
    a.dims.push_back(var->dims[i]);
  std::size_t n = 1;
  for (auto d : a.dims)
    n *= d;
  const bool numeric = var->data != nullptr && !var->isComplex;
  switch (numeric ? var->class_type : MAT_C_EMPTY) {
    case MAT_C_DOUBLE:
      copyAs<double>(var, n, a.values);
      break;
    case MAT_C_SINGLE:
      copyAs<float>(var, n, a.values);
      break;
    case MAT_C_INT8:
      copyAs<std::int8_t>(var, n, a.values);
      break;
    case MAT_C_UINT8:
      copyAs<std::uint8_t>(var, n, a.values);
      break;
    case MAT_C_INT16:
      copyAs<std::int16_t>(var, n, a.values);
      break;
    case MAT_C_UINT16:
      copyAs<std::uint16_t>(var, n, a.values);
      break;
    case MAT_C_INT32:
      copyAs<std::int32_t>(var, n, a.values);
      break;
    case MAT_C_UINT32:
      copyAs<std::uint32_t>(var, n, a.values);
      break;
    case MAT_C_INT64:
      copyAs<std::int64_t>(var, n, a.values);
      break;
    case MAT_C_UINT64:
      copyAs<std::uint64_t>(var, n, a.values);
      break;
    default:
      Mat_VarFree(var);
      throw Error(path_, "variable '" + name + "' is not a real numeric array");
  }
  Mat_VarFree(var);
  return a;
}

void writeMat(const std::string& path, const std::vector<MatVariable>& variables) {
  const std::string tmp = temporaryFileFor(path);
  // A fixed header text: matio's default carries the creation time, which would make the same
  // dataset differ byte for byte between runs.
  mat_t* mat =
      Mat_CreateVer(tmp.c_str(), "MATLAB 5.0 MAT-file, written by graspscope", MAT_FT_MAT5);

  if (!mat) throw Error(path, "cannot create MAT file");
  for (const auto& v : variables) {
    std::vector<size_t> dims(v.array.dims.begin(), v.array.dims.end());
    std::vector<std::uint8_t> buffer;
    matio_classes cls = MAT_C_DOUBLE;
    matio_types type = MAT_T_DOUBLE;
    const std::size_t n = v.array.values.size();
    auto fill = [&](auto tag) {
      using T = decltype(tag);
      buffer.resize(n * sizeof(T));
      for (std::size_t i = 0; i < n; ++i) {
        const T x = static_cast<T>(v.array.values[i]);
        std::memcpy(&buffer[i * sizeof(T)], &x, sizeof(T));
      }
    };
    switch (v.array.storedAs) {
      case MatClass::Single:
        cls = MAT_C_SINGLE;
        type = MAT_T_SINGLE;
        fill(float{});
        break;
      case MatClass::Int32:
        cls = MAT_C_INT32;
        type = MAT_T_INT32;
        fill(std::int32_t{});
        break;
      case MatClass::Int64:
        cls = MAT_C_INT64;
        type = MAT_T_INT64;
        fill(std::int64_t{});
        break;
      case MatClass::UInt8:
        cls = MAT_C_UINT8;
        type = MAT_T_UINT8;
        fill(std::uint8_t{});
        break;
      case MatClass::UInt16:
        cls = MAT_C_UINT16;
        type = MAT_T_UINT16;
        fill(std::uint16_t{});
        break;
      default:
        fill(double{});
        break;
    }
    matvar_t* var = Mat_VarCreate(v.name.c_str(), cls, type, static_cast<int>(dims.size()),
                                  dims.data(), buffer.data(), 0);
    const bool ok = var && Mat_VarWrite(mat, var, MAT_COMPRESSION_NONE) == 0;
    if (var) Mat_VarFree(var);
    if (!ok) {
      Mat_Close(mat);
      discardTemporary(tmp);
      throw Error(path, "cannot write variable '" + v.name + "'");
    }
  }
  Mat_Close(mat);
  commitFile(tmp, path);
}

}  // namespace graspscope::io
