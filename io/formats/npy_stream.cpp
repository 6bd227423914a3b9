// graspscope: io/formats/npy_stream.cpp
#include "io/formats/npy_stream.h"

#include "io/formats/zip_member_size.h"

#include <unistd.h>
#include <zip.h>
#include <cstdio>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "engine/core/error.h"
#include "io/formats/atomic_file.h"

namespace graspscope::io {

// Member times are fixed (2020-01-01) so that the same data gives the same archive bytes.
constexpr time_t kFixedZipTime = 1577836800;

NpyFileWriter::NpyFileWriter(const std::string& path, DType dtype,
                             const std::vector<std::size_t>& shape)
    : path_(path) {
  std::size_t count = 1;
  for (auto s : shape)
    count *= s;
  expected_ = count * dtypeSize(dtype);
  const std::vector<std::uint8_t> header = encodeNpyHeader(dtype, shape);
  std::error_code ec;
  if (std::filesystem::path(path).has_parent_path())
    std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ec);
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_) throw Error(path, std::string("cannot write: ") + std::strerror(errno));
  if (std::fwrite(header.data(), 1, header.size(), file_) != header.size())
    throw Error(path, "write failed");
}

NpyFileWriter::~NpyFileWriter() {
  if (file_) std::fclose(file_);
}

void NpyFileWriter::append(const void* data, std::size_t bytes) {
  if (written_ + bytes > expected_) throw Error(path_, "more data than the npy header promises");
  if (bytes && std::fwrite(data, 1, bytes, file_) != bytes)
    throw Error(path_, "write failed (disk full?)");
  written_ += bytes;
}

void NpyFileWriter::finish() {
  if (written_ != expected_)
    throw Error(path_, "npy data incomplete: " + std::to_string(written_) + " of " +
                           std::to_string(expected_) + " bytes");
  if (std::fflush(file_) != 0 || ::fsync(fileno(file_)) != 0) throw Error(path_, "write failed");
  std::fclose(file_);
  file_ = nullptr;
}

void writeNpzFromFiles(const std::string& path,
                       const std::vector<std::pair<std::string, std::string>>& members, int level) {
  const std::string tmp = temporaryFileFor(path);
  int err = 0;
  zip_t* archive = zip_open(tmp.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &err);
  if (!archive) throw Error(path, "cannot create archive");
  for (const auto& [name, file] : members) {
    zip_source_t* src = zip_source_file(archive, file.c_str(), 0, -1);
    const zip_int64_t index =
        src ? zip_file_add(archive, (name + ".npy").c_str(), src, ZIP_FL_OVERWRITE) : -1;
    if (index < 0) {
      if (src) zip_source_free(src);
      zip_discard(archive);
      discardTemporary(tmp);
      throw Error(path, "cannot add member '" + name + "' from " + file);
    }
    zip_set_file_compression(archive, static_cast<zip_uint64_t>(index),
                             level > 0 ? ZIP_CM_DEFLATE : ZIP_CM_STORE,
                             static_cast<zip_uint32_t>(level));
    zip_file_set_mtime(archive, static_cast<zip_uint64_t>(index), kFixedZipTime, 0);
  }
  if (zip_close(archive) != 0) {
    const std::string why = zip_strerror(archive);
    zip_discard(archive);
    discardTemporary(tmp);
    throw Error(path, "cannot write archive: " + why);
  }
  commitFile(tmp, path);
}

struct NpzMemberStream::Impl {
  zip_t* archive = nullptr;
  zip_file_t* file = nullptr;
  ~Impl() {
    if (file) zip_fclose(file);
    if (archive) zip_discard(archive);
  }
};

NpzMemberStream::NpzMemberStream(const std::string& npzPath, const std::string& name)
    : source_(npzPath + "[" + name + "]"), impl_(std::make_unique<Impl>()) {
  if (!std::filesystem::exists(npzPath)) throw Error(npzPath, "no such file");
  int err = 0;
  impl_->archive = zip_open(npzPath.c_str(), ZIP_RDONLY, &err);
  if (!impl_->archive) throw Error(npzPath, "is not a readable .npz (zip) archive");
  if (zip_name_locate(impl_->archive, (name + ".npy").c_str(), 0) < 0)
    throw Error(npzPath, "has no array '" + name + "'");
  const std::uint64_t memberSize = checkedMemberSize(impl_->archive, name + ".npy", source_);
  impl_->file = zip_fopen(impl_->archive, (name + ".npy").c_str(), 0);
  if (!impl_->file)
    throw Error(source_, "cannot open member (unsupported compression or encryption)");
  // Magic, version and the header length field; then the header itself.
  std::vector<std::uint8_t> head(10);
  readExactly(head.data(), 10);
  std::size_t headerLen = head[8] | (std::size_t(head[9]) << 8);
  if (head[6] >= 2) {
    head.resize(12);
    readExactly(head.data() + 10, 2);
    headerLen = head[8] | (std::size_t(head[9]) << 8) | (std::size_t(head[10]) << 16) |
                (std::size_t(head[11]) << 24);
  }
  const std::size_t prefix = head.size();
  head.resize(prefix + headerLen);
  readExactly(head.data() + prefix, headerLen);
  const NpyHeader h = parseNpyHeader(head.data(), head.size(), source_);
  if (h.fortranOrder && h.shape.size() > 1)
    throw Error(source_, "Fortran-ordered arrays cannot be streamed");
  if (h.bigEndian) throw Error(source_, "big-endian arrays cannot be streamed");
  dtype_ = h.dtype;
  shape_ = h.shape;
  // The shape must describe exactly the member's bytes; rows are allocated from it.
  std::uint64_t elements = 1;
  for (std::size_t d : shape_)
    if (d != 0 && elements > memberSize / d) {
      elements = memberSize + 1;  // more than the member can hold, without overflow
      break;
    } else {
      elements *= d;
    }
  const std::uint64_t dataBytes = memberSize - std::min<std::uint64_t>(memberSize, head.size());
  if (elements > dataBytes || elements * dtypeSize(dtype_) != dataBytes)
    throw Error(source_, "its header's shape does not match the member's " +
                             std::to_string(dataBytes) + " data bytes");
}

NpzMemberStream::~NpzMemberStream() = default;

void NpzMemberStream::readExactly(void* dst, std::size_t bytes) {
  auto* p = static_cast<std::uint8_t*>(dst);
  std::size_t done = 0;
  while (done < bytes) {
    const zip_int64_t n = zip_fread(impl_->file, p + done, bytes - done);
    if (n <= 0) throw Error(source_, "member is truncated or corrupt");
    done += static_cast<std::size_t>(n);
  }
}

std::size_t NpzMemberStream::rowElements() const {
  std::size_t n = 1;
  for (std::size_t i = 1; i < shape_.size(); ++i)
    n *= shape_[i];
  return n;
}

void NpzMemberStream::readRows(std::size_t rows, std::vector<std::uint8_t>& out) {
  if (rows > rowsLeft()) throw Error(source_, "read past the end of the array");
  out.resize(rows * rowElements() * dtypeSize(dtype_));
  readExactly(out.data(), out.size());
  rowsRead_ += rows;
}

void NpzMemberStream::readRows(std::size_t rows, std::vector<float>& out) {
  std::vector<std::uint8_t> raw;
  readRows(rows, raw);
  NpyArray a;
  a.dtype = dtype_;
  a.shape = {raw.size() / dtypeSize(dtype_)};
  a.bytes = std::move(raw);
  out = a.toFloat();
}

}  // namespace graspscope::io
