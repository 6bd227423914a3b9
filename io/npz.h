// graspscope: io/npz.h — NumPy .npz archives (zip files of .npy members) through libzip.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "io/npy.h"

namespace graspscope::io {

/// An .npz archive opened for reading. Members are read one at a time (stored or deflated),
/// so a large archive is never held in memory whole.
class NpzReader {
 public:
  /// Opens `path`; throws graspscope::Error when it is missing or not a zip archive.
  explicit NpzReader(const std::string& path);
  ~NpzReader();
  NpzReader(const NpzReader&) = delete;
  NpzReader& operator=(const NpzReader&) = delete;

  /// Array names ("points" for the member "points.npy"), in archive order.
  std::vector<std::string> names() const;
  bool has(const std::string& name) const;
  /// Reads and parses one member; throws graspscope::Error naming "path[name]".
  NpyArray read(const std::string& name) const;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// One array to write into an .npz.
struct NpzMember {
  std::string name;  ///< without ".npy"
  DType dtype;
  std::vector<std::size_t> shape;
  const void* data;
};

/// Writes an .npz (deflated like np.savez_compressed when `compress`, stored like np.savez
/// otherwise), atomically: a temporary file beside it, then rename.
void writeNpz(const std::string& path, const std::vector<NpzMember>& members, bool compress = true);

}  // namespace graspscope::io
