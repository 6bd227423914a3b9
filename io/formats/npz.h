// graspscope: io/formats/npz.h — NumPy .npz archives (zip files of .npy members) through libzip.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "io/formats/npy.h"

namespace graspscope::io {

/// An .npz archive opened for reading. Members are read one at a time (stored or deflated),
/// so a large archive is never held in memory whole.
/// Named arrays to read (an .npz archive, or arrays a caller holds in memory), for readers
/// that take either (io/formats/prediction_bundle.h).
class ArraySource {
 public:
  virtual ~ArraySource() = default;
  virtual bool has(const std::string& name) const = 0;
  /// Reads one array; throws graspscope::Error naming "path[name]".
  virtual NpyArray read(const std::string& name) const = 0;
  /// What messages call the source (a file path, or "bundle" for Python's dict).
  virtual const std::string& path() const = 0;
};

/// Arrays held in memory under their names.
class MemoryArrays : public ArraySource {
 public:
  MemoryArrays(std::string name, std::map<std::string, NpyArray> arrays)
      : name_(std::move(name)), arrays_(std::move(arrays)) {}
  bool has(const std::string& name) const override { return arrays_.count(name) > 0; }
  NpyArray read(const std::string& name) const override;
  const std::string& path() const override { return name_; }

 private:
  std::string name_;
  std::map<std::string, NpyArray> arrays_;
};

class NpzReader : public ArraySource {
 public:
  /// Opens `path`; throws graspscope::Error when it is missing or not a zip archive.
  explicit NpzReader(const std::string& path);
  ~NpzReader();
  NpzReader(const NpzReader&) = delete;
  NpzReader& operator=(const NpzReader&) = delete;

  /// Array names ("points" for the member "points.npy"), in archive order.
  std::vector<std::string> names() const;
  bool has(const std::string& name) const override;
  /// Reads and parses one member; throws graspscope::Error naming "path[name]".
  NpyArray read(const std::string& name) const override;
  const std::string& path() const override { return path_; }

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
