// graspscope: io/formats/npz.cpp
#include "io/formats/npz.h"

#include "io/formats/zip_member_size.h"

#include <unistd.h>
#include <zip.h>

#include <cstdio>
#include <filesystem>

#include "engine/core/error.h"
#include "io/formats/atomic_file.h"

namespace graspscope::io {

// Member times are fixed (2020-01-01) so that the same data gives the same archive bytes.
constexpr time_t kFixedZipTime = 1577836800;

struct NpzReader::Impl {
  zip_t* archive = nullptr;
};

NpzReader::NpzReader(const std::string& path) : path_(path), impl_(std::make_unique<Impl>()) {
  requireFile(path);
  int err = 0;
  impl_->archive = zip_open(path.c_str(), ZIP_RDONLY, &err);
  if (!impl_->archive) {
    zip_error_t ze;
    zip_error_init_with_code(&ze, err);
    const std::string why = zip_error_strerror(&ze);
    zip_error_fini(&ze);
    throw Error(path, "is not a readable .npz (zip) archive: " + why);
  }
}

NpzReader::~NpzReader() {
  if (impl_->archive) zip_discard(impl_->archive);
}

std::vector<std::string> NpzReader::names() const {
  std::vector<std::string> out;
  const zip_int64_t n = zip_get_num_entries(impl_->archive, 0);
  for (zip_int64_t i = 0; i < n; ++i) {
    std::string name = zip_get_name(impl_->archive, static_cast<zip_uint64_t>(i), 0);
    if (name.size() > 4 && name.compare(name.size() - 4, 4, ".npy") == 0)
      name.resize(name.size() - 4);
    out.push_back(name);
  }
  return out;
}

bool NpzReader::has(const std::string& name) const {
  return zip_name_locate(impl_->archive, (name + ".npy").c_str(), 0) >= 0;
}

NpyArray NpzReader::read(const std::string& name) const {
  const std::string member = name + ".npy", source = path_ + "[" + name + "]";
  zip_stat_t st;
  zip_stat_init(&st);
  if (zip_stat(impl_->archive, member.c_str(), 0, &st) != 0) {
    std::string known;
    for (const auto& n : names())
      known += (known.empty() ? "" : ", ") + n;
    throw Error(path_, "has no array '" + name +
                           "' (it holds: " + (known.empty() ? "nothing" : known) + ")");
  }
  const std::uint64_t size = checkedMemberSize(impl_->archive, member, source);
  zip_file_t* file = zip_fopen(impl_->archive, member.c_str(), 0);
  if (!file) throw Error(source, "cannot open member (unsupported compression or encryption)");
  // Grown as data arrives: even a plausible declared size is only believed once it is read.
  constexpr std::uint64_t kChunk = std::uint64_t{16} << 20;
  std::vector<std::uint8_t> bytes;
  bytes.reserve(static_cast<std::size_t>(std::min(size, kChunk * 4)));
  while (bytes.size() < size) {
    const std::size_t at = bytes.size();
    const auto chunk = static_cast<std::size_t>(std::min(size - at, kChunk));
    bytes.resize(at + chunk);
    const zip_int64_t n = zip_fread(file, bytes.data() + at, chunk);
    bytes.resize(at + static_cast<std::size_t>(std::max<zip_int64_t>(n, 0)));
    if (n <= 0) break;
  }
  zip_fclose(file);
  if (bytes.size() != size) throw Error(source, "member is truncated or corrupt");
  return parseNpy(bytes.data(), bytes.size(), source);
}

NpyArray MemoryArrays::read(const std::string& name) const {
  const auto it = arrays_.find(name);
  if (it == arrays_.end()) throw Error(name_ + "[" + name + "]", "no such array");
  return it->second;
}

void writeNpz(const std::string& path, const std::vector<NpzMember>& members, bool compress) {
  const std::string tmp = temporaryFileFor(path);
  int err = 0;
  zip_t* archive = zip_open(tmp.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &err);
  if (!archive) throw Error(path, "cannot create archive");
  // libzip reads the sources when the archive is closed: keep every encoded member alive.
  std::vector<std::vector<std::uint8_t>> encoded;
  encoded.reserve(members.size());
  for (const auto& m : members) {
    encoded.push_back(encodeNpy(m.dtype, m.shape, m.data));
    zip_source_t* src = zip_source_buffer(archive, encoded.back().data(), encoded.back().size(), 0);
    const zip_int64_t index =
        src ? zip_file_add(archive, (m.name + ".npy").c_str(), src, ZIP_FL_OVERWRITE) : -1;
    if (index < 0) {
      if (src) zip_source_free(src);
      zip_discard(archive);
      discardTemporary(tmp);
      throw Error(path, "cannot add member '" + m.name + "'");
    }
    zip_set_file_compression(archive, static_cast<zip_uint64_t>(index),
                             compress ? ZIP_CM_DEFLATE : ZIP_CM_STORE, compress ? 1 : 0);
    zip_file_set_mtime(archive, static_cast<zip_uint64_t>(index), kFixedZipTime, 0);
  }
  if (zip_close(archive) != 0) {
    zip_discard(archive);
    discardTemporary(tmp);
    throw Error(path, "cannot write archive");
  }
  commitFile(tmp, path);
}

}  // namespace graspscope::io
