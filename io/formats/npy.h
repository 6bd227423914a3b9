// graspscope: io/formats/npy.h
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace graspscope::io {

/// Element types of .npy arrays that graspscope reads and writes.
enum class DType {
  Bool,
  Int8,
  UInt8,
  Int16,
  UInt16,
  Int32,
  UInt32,
  Int64,
  UInt64,
  Float32,
  Float64
};

/// Bytes per element.
std::size_t dtypeSize(DType t);
/// NumPy's name ("float32", "uint16", ...), for messages.
std::string_view dtypeName(DType t);

/// A NumPy array in C order (Fortran-ordered files are transposed on read), little-endian in
/// memory whatever the file's byte order was.
struct NpyArray {
  DType dtype = DType::Float64;
  std::vector<std::size_t> shape;
  std::vector<std::uint8_t> bytes;

  std::size_t count() const;
  /// "(N, 17) float64", for messages.
  std::string describe() const;
  /// Every element converted to double / float, in C order.
  std::vector<double> toDouble() const;
  std::vector<float> toFloat() const;
  /// Every element converted to int64 (bools and floats truncate; floats beyond int64's range
  /// saturate and NaN becomes INT64_MIN, so a caller's range check refuses them).
  std::vector<std::int64_t> toInt64() const;
  bool isFloating() const { return dtype == DType::Float32 || dtype == DType::Float64; }
};

/// What an .npy header says.
struct NpyHeader {
  DType dtype = DType::Float64;
  std::vector<std::size_t> shape;
  bool fortranOrder = false;
  bool bigEndian = false;
  std::size_t dataOffset = 0;  ///< bytes of magic + length field + header
  std::size_t count() const;
};

/// Parses the header at the start of `data` (at least its first `size` bytes); throws
/// graspscope::Error naming `source` for a bad magic, version, dtype or shape.
NpyHeader parseNpyHeader(const std::uint8_t* data, std::size_t size, const std::string& source);
/// The header bytes NumPy writes for this dtype and shape (C order, little-endian).
std::vector<std::uint8_t> encodeNpyHeader(DType dtype, const std::vector<std::size_t>& shape);

/// Parses an .npy image held in memory (format versions 1.0, 2.0, 3.0). `source` names it in
/// errors: unsupported dtype, structured arrays, truncated data, bad header.
NpyArray parseNpy(const std::uint8_t* data, std::size_t size, const std::string& source);
/// Reads an .npy file.
NpyArray readNpy(const std::string& path);

/// Encodes an array as .npy version 1.0 (2.0 if the header needs it), C order, little-endian,
/// with NumPy's own header layout (64-byte aligned, space padded, '\n' terminated).
std::vector<std::uint8_t> encodeNpy(DType dtype, const std::vector<std::size_t>& shape,
                                    const void* data);
/// encodeNpy + an atomic write.
void writeNpy(const std::string& path, DType dtype, const std::vector<std::size_t>& shape,
              const void* data);

}  // namespace graspscope::io
