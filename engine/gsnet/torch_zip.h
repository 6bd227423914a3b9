// graspscope: engine/gsnet/torch_zip.h — the zip container of PyTorch weight files (Python's
// torch.save since 1.6, and LibTorch's torch::serialize archives, graspscope's own format),
// read without LibTorch so that it builds with clang for its fuzzer.
//
// Both writers store their members uncompressed under one folder ("archive/data.pkl",
// ".model.pt/constants.pkl"). LibTorch's own reader (PyTorchStreamReader) leaks its zip state
// when it throws from its constructor, e.g. on an archive without a version record (found by
// fuzz_weights), so graspscope checks every archive here before LibTorch sees it.
#pragma once

#include <cstdint>
#include <fstream>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "engine/gsnet/python_pickle.h"  // TorchSaveError

namespace graspscope::gsnet {

/// One member of a zip archive, as its central directory describes it.
struct ZipMember {
  std::string name;
  std::uint16_t flags = 0, method = 0;
  std::uint32_t crc32 = 0;
  std::uint64_t compressedSize = 0, size = 0, localHeaderOffset = 0;
};

/// A zip archive read through its central directory (ZIP64 included). Members are read on
/// demand and checked against their CRC-32; only stored (uncompressed) members can be read.
class TorchZipArchive {
 public:
  /// Opens `path` and reads its directory. Throws TorchSaveError naming `path` when the file
  /// cannot be opened or is not a complete zip archive (truncated, damaged directory, members
  /// outside the file).
  explicit TorchZipArchive(const std::string& path);

  const std::string& path() const { return path_; }
  const std::vector<ZipMember>& members() const { return members_; }
  /// The folder every record name is relative to: the first member's name up to its first
  /// '/', as LibTorch reads it (empty when that member is not in a folder).
  const std::string& folder() const { return folder_; }
  /// The member `folder()/name`, or nullptr.
  const ZipMember* find(const std::string& name) const;
  bool has(const std::string& name) const { return find(name) != nullptr; }
  /// The bytes of member `folder()/name`. Throws TorchSaveError when it is missing,
  /// compressed or encrypted, runs past the file, or fails its CRC-32.
  std::vector<char> read(const std::string& name) const;
  /// The same into `out`, which holds the member's size() bytes (a tensor's storage: one copy
  /// from the file, none through a temporary buffer).
  void readInto(const std::string& name, char* out) const;
  /// Throws TorchSaveError unless LibTorch's reader can open the archive without throwing
  /// from its constructor: members in a folder, and a readable record format version
  /// (`.data/version`, else `version`) that LibTorch 1.13 supports (1 to 10).
  void checkLibTorchCanOpen() const;

 private:
  std::string path_;
  std::vector<ZipMember> members_;
  std::string folder_;
  std::unordered_map<std::string, std::size_t> byName_;  // the first member of each name
  std::uint64_t fileSize_ = 0;
  std::unique_ptr<std::ifstream> in_;  // reads are const; the stream position is not state
};

}  // namespace graspscope::gsnet
