// graspscope: io/formats/mat_file.h
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace graspscope::io {

/// Numeric classes a MATLAB array can be stored as (only what GraspNet meta files use).
enum class MatClass { Double, Single, Int32, Int64, UInt8, UInt16, Other };

/// A numeric MATLAB array: its dimensions and its values converted to double, in MATLAB's
/// column-major order (element (i, j, k) at i + d0·(j + d1·k)).
struct MatArray {
  std::vector<std::size_t> dims;
  std::vector<double> values;
  MatClass storedAs = MatClass::Double;

  std::size_t count() const { return values.size(); }
  double at(std::size_t i, std::size_t j, std::size_t k = 0) const {
    return values[i + dims[0] * (j + (dims.size() > 1 ? dims[1] : 1) * k)];
  }
  /// "3x4x9 single", for messages.
  std::string describe() const;
};

/// A MATLAB .mat file (v5, v7.3 where matio supports it) opened for reading with matio.
class MatFile {
 public:
  /// Opens `path`; throws graspscope::Error when it is missing or not a MAT file.
  explicit MatFile(const std::string& path);
  ~MatFile();
  MatFile(const MatFile&) = delete;
  MatFile& operator=(const MatFile&) = delete;

  bool has(const std::string& name) const;
  /// The numeric array `name`; throws graspscope::Error naming the file and the key when it is
  /// missing or not numeric.
  MatArray get(const std::string& name) const;
  const std::string& path() const { return path_; }

 private:
  /// Refuses a numeric variable whose dimensions claim more data than the file can hold.
  void checkDeclaredSize(const std::string& name) const;
  std::string path_;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// One variable to write: name, dimensions, column-major values and the class to store.
struct MatVariable {
  std::string name;
  MatArray array;
};

/// Writes a MAT v5 file (atomically: temporary file, then rename).
void writeMat(const std::string& path, const std::vector<MatVariable>& variables);

}  // namespace graspscope::io
