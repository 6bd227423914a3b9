// graspscope: io/formats/npy_stream.h — .npy data too large to hold: written in chunks to a file,
// read in chunks from a member of an .npz, and packed into .npz archives from files.
#pragma once

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "io/formats/npy.h"

namespace graspscope::io {

/// Writes one .npy file of a known dtype and shape, its data appended chunk by chunk.
/// Checks on finish() that exactly the promised number of bytes arrived.
class NpyFileWriter {
 public:
  NpyFileWriter(const std::string& path, DType dtype, const std::vector<std::size_t>& shape);
  ~NpyFileWriter();
  NpyFileWriter(const NpyFileWriter&) = delete;
  NpyFileWriter& operator=(const NpyFileWriter&) = delete;
  void append(const void* data, std::size_t bytes);
  void finish();
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
  std::size_t expected_ = 0, written_ = 0;
};

/// Packs existing .npy files into an .npz (member name + ".npy"), deflated at `level`
/// (0 = stored), atomically. libzip streams the files, so nothing is held in memory.
void writeNpzFromFiles(const std::string& path,
                       const std::vector<std::pair<std::string, std::string>>& members,
                       int level = 1);

/// Reads one member of an .npz sequentially: the header first, then the data in chunks.
class NpzMemberStream {
 public:
  /// Opens `name` inside `npzPath`; throws graspscope::Error naming "npzPath[name]".
  NpzMemberStream(const std::string& npzPath, const std::string& name);
  ~NpzMemberStream();
  NpzMemberStream(const NpzMemberStream&) = delete;
  NpzMemberStream& operator=(const NpzMemberStream&) = delete;

  DType dtype() const { return dtype_; }
  const std::vector<std::size_t>& shape() const { return shape_; }
  /// Elements per index of the first axis (the product of the other dimensions).
  std::size_t rowElements() const;
  /// Reads the next `rows` rows (of the first axis) into `out` as raw little-endian bytes.
  void readRows(std::size_t rows, std::vector<std::uint8_t>& out);
  /// Reads the next rows converted to float / to bytes (bool, uint8).
  void readRows(std::size_t rows, std::vector<float>& out);
  std::size_t rowsLeft() const { return shape_.empty() ? 0 : shape_[0] - rowsRead_; }

 private:
  void readExactly(void* dst, std::size_t bytes);
  std::string source_;
  struct Impl;
  std::unique_ptr<Impl> impl_;
  DType dtype_ = DType::Float32;
  std::vector<std::size_t> shape_;
  std::size_t rowsRead_ = 0;
};

}  // namespace graspscope::io
