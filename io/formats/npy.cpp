// graspscope: io/formats/npy.cpp
#include "io/formats/npy.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <type_traits>

#include "engine/core/error.h"
#include "io/formats/atomic_file.h"

namespace graspscope::io {
namespace {

struct DTypeInfo {
  DType type;
  char kind;  // NumPy kind letter: b, i, u, f
  std::size_t size;
  std::string_view name;
};

constexpr DTypeInfo kTypes[] = {
    {DType::Bool, 'b', 1, "bool"},       {DType::Int8, 'i', 1, "int8"},
    {DType::UInt8, 'u', 1, "uint8"},     {DType::Int16, 'i', 2, "int16"},
    {DType::UInt16, 'u', 2, "uint16"},   {DType::Int32, 'i', 4, "int32"},
    {DType::UInt32, 'u', 4, "uint32"},   {DType::Int64, 'i', 8, "int64"},
    {DType::UInt64, 'u', 8, "uint64"},   {DType::Float32, 'f', 4, "float32"},
    {DType::Float64, 'f', 8, "float64"},
};

const DTypeInfo& info(DType t) {
  return kTypes[static_cast<int>(t)];
}

// Finds the value text after 'key': in a Python dict literal.
std::string_view dictValue(std::string_view header, std::string_view key, const std::string& src) {
  const std::string quoted1 = "'" + std::string(key) + "'",
                    quoted2 = "\"" + std::string(key) + "\"";
  std::size_t pos = header.find(quoted1);
  std::size_t len = quoted1.size();
  if (pos == std::string_view::npos) pos = header.find(quoted2);
  if (pos == std::string_view::npos)
    throw Error(src, "npy header has no '" + std::string(key) + "'");
  pos = header.find(':', pos + len);
  if (pos == std::string_view::npos) throw Error(src, "npy header is malformed");
  return header.substr(pos + 1);
}

DType parseDescr(std::string_view v, bool& swap, const std::string& src) {
  while (!v.empty() && v.front() == ' ')
    v.remove_prefix(1);
  if (!v.empty() && v.front() == '[')
    throw Error(src,
                "structured (record) npy arrays are not supported; save a plain numeric array");
  if (v.empty() || (v.front() != '\'' && v.front() != '"'))
    throw Error(src, "npy header has a bad 'descr'");
  const char q = v.front();
  const auto end = v.find(q, 1);
  const std::string_view d = v.substr(1, end - 1);
  if (d.size() < 3) throw Error(src, "unsupported npy dtype '" + std::string(d) + "'");
  const char order = d[0], kind = d[1];
  const std::size_t size = std::strtoul(std::string(d.substr(2)).c_str(), nullptr, 10);
  swap = (order == '>') && size > 1;
  if (order != '<' && order != '|' && order != '>' && order != '=')
    throw Error(src, "unsupported npy byte order in '" + std::string(d) + "'");
  for (const auto& t : kTypes)
    if (t.kind == kind && t.size == size) return t.type;
  throw Error(src, "unsupported npy dtype '" + std::string(d) +
                       "' (supported: bool, int8..int64, uint8..uint64, float32, float64)");
}

std::vector<std::size_t> parseShape(std::string_view v, const std::string& src) {
  const auto open = v.find('('), close = v.find(')');
  if (open == std::string_view::npos || close == std::string_view::npos || close < open)
    throw Error(src, "npy header has a bad 'shape'");
  std::vector<std::size_t> shape;
  std::string inner(v.substr(open + 1, close - open - 1));
  std::stringstream ss(inner);
  std::string item;
  while (std::getline(ss, item, ',')) {
    item.erase(std::remove(item.begin(), item.end(), ' '), item.end());
    if (item.empty()) continue;
    if (!std::all_of(item.begin(), item.end(), ::isdigit))
      throw Error(src, "npy header has a bad 'shape'");
    // from_chars, not stoull: a dimension beyond 64 bits (found by fuzzing) made stoull throw
    // std::out_of_range, which escaped as an internal error.
    std::uint64_t dim = 0;
    const auto [end, ec] = std::from_chars(item.data(), item.data() + item.size(), dim);
    if (ec != std::errc() || end != item.data() + item.size())
      throw Error(src, "npy header has a 'shape' dimension beyond 64 bits: " + item.substr(0, 40));
    shape.push_back(static_cast<std::size_t>(dim));
  }
  return shape;
}

template <class T, class F>
void forEach(const NpyArray& a, F f) {
  const std::size_t n = a.count();
  for (std::size_t i = 0; i < n; ++i) {
    T v;
    std::memcpy(&v, a.bytes.data() + i * sizeof(T), sizeof(T));
    f(i, v);
  }
}

/// static_cast without its undefined cases (found by fuzzing): a floating value outside Out's
/// range saturates and NaN becomes Out's lowest value when Out is an integer, so callers' range
/// checks refuse them; a double beyond float's range becomes ±inf, as IEEE rounding would.
template <class Out, class In>
Out castChecked(In v) {
  if constexpr (std::is_floating_point_v<In> && std::is_integral_v<Out>) {
    constexpr Out lo = std::numeric_limits<Out>::lowest(), hi = std::numeric_limits<Out>::max();
    if (std::isnan(v) || v <= static_cast<In>(lo)) return lo;
    if (v >= static_cast<In>(hi)) return hi;  // hi rounds up to 2^63 in double: >= is exact
    return static_cast<Out>(v);
  } else if constexpr (std::is_same_v<In, double> && std::is_same_v<Out, float>) {
    constexpr double fmax = std::numeric_limits<float>::max();
    if (v > fmax) return std::numeric_limits<float>::infinity();
    if (v < -fmax) return -std::numeric_limits<float>::infinity();
    return static_cast<float>(v);
  } else {
    return static_cast<Out>(v);
  }
}

template <class Out>
std::vector<Out> convert(const NpyArray& a) {
  std::vector<Out> out(a.count());
  auto put = [&](std::size_t i, auto v) { out[i] = castChecked<Out>(v); };
  switch (a.dtype) {
    case DType::Bool:
      forEach<std::uint8_t>(a, [&](std::size_t i, std::uint8_t v) { out[i] = v ? 1 : 0; });
      break;
    case DType::Int8:
      forEach<std::int8_t>(a, put);
      break;
    case DType::UInt8:
      forEach<std::uint8_t>(a, put);
      break;
    case DType::Int16:
      forEach<std::int16_t>(a, put);
      break;
    case DType::UInt16:
      forEach<std::uint16_t>(a, put);
      break;
    case DType::Int32:
      forEach<std::int32_t>(a, put);
      break;
    case DType::UInt32:
      forEach<std::uint32_t>(a, put);
      break;
    case DType::Int64:
      forEach<std::int64_t>(a, put);
      break;
    case DType::UInt64:
      forEach<std::uint64_t>(a, put);
      break;
    case DType::Float32:
      forEach<float>(a, put);
      break;
    case DType::Float64:
      forEach<double>(a, put);
      break;
  }
  return out;
}

// Reorders a Fortran-ordered buffer (first index fastest) into C order.
std::vector<std::uint8_t> fortranToC(const std::vector<std::uint8_t>& in,
                                     const std::vector<std::size_t>& shape, std::size_t item) {
  const std::size_t n = in.size() / std::max<std::size_t>(item, 1);
  std::vector<std::uint8_t> out(in.size());
  std::vector<std::size_t> idx(shape.size(), 0);
  for (std::size_t c = 0; c < n; ++c) {
    std::size_t f = 0, stride = 1;
    for (std::size_t d = 0; d < shape.size(); ++d) {
      f += idx[d] * stride;
      stride *= shape[d];
    }
    std::memcpy(&out[c * item], &in[f * item], item);
    for (std::size_t d = shape.size(); d-- > 0;) {  // advance the C-order multi-index
      if (++idx[d] < shape[d]) break;
      idx[d] = 0;
    }
  }
  return out;
}

}  // namespace

std::size_t dtypeSize(DType t) {
  return info(t).size;
}
std::string_view dtypeName(DType t) {
  return info(t).name;
}

std::size_t NpyArray::count() const {
  std::size_t n = 1;
  for (auto s : shape)
    n *= s;
  return n;
}

std::string NpyArray::describe() const {
  std::string s = "(";
  for (std::size_t i = 0; i < shape.size(); ++i)
    s += (i ? ", " : "") + std::to_string(shape[i]);
  if (shape.size() == 1) s += ",";
  return s + ") " + std::string(dtypeName(dtype));
}

std::vector<double> NpyArray::toDouble() const {
  return convert<double>(*this);
}
std::vector<float> NpyArray::toFloat() const {
  return convert<float>(*this);
}
std::vector<std::int64_t> NpyArray::toInt64() const {
  return convert<std::int64_t>(*this);
}

std::size_t NpyHeader::count() const {
  std::size_t n = 1;
  for (auto v : shape)
    n *= v;
  return n;
}

NpyHeader parseNpyHeader(const std::uint8_t* data, std::size_t size, const std::string& src) {
  static const char kMagic[] = "\x93NUMPY";
  if (size < 10 || std::memcmp(data, kMagic, 6) != 0)
    throw Error(src, "is not an .npy file (bad magic)");
  const int major = data[6];
  std::size_t headerLen = 0, offset = 0;
  if (major == 1) {
    headerLen = data[8] | (std::size_t(data[9]) << 8);
    offset = 10;
  } else if (major == 2 || major == 3) {
    if (size < 12) throw Error(src, "npy file is truncated");
    headerLen = data[8] | (std::size_t(data[9]) << 8) | (std::size_t(data[10]) << 16) |
                (std::size_t(data[11]) << 24);
    offset = 12;
  } else {
    throw Error(src, "unsupported npy format version " + std::to_string(major) + "." +
                         std::to_string(data[7]));
  }
  if (offset + headerLen > size) throw Error(src, "npy file is truncated inside its header");
  const std::string_view header(reinterpret_cast<const char*>(data + offset), headerLen);
  NpyHeader h;
  h.dtype = parseDescr(dictValue(header, "descr", src), h.bigEndian, src);
  std::string_view fo = dictValue(header, "fortran_order", src);
  while (!fo.empty() && fo.front() == ' ')
    fo.remove_prefix(1);
  h.fortranOrder = fo.substr(0, 4) == "True";
  h.shape = parseShape(dictValue(header, "shape", src), src);
  h.dataOffset = offset + headerLen;
  return h;
}

NpyArray parseNpy(const std::uint8_t* data, std::size_t size, const std::string& src) {
  const NpyHeader h = parseNpyHeader(data, size, src);
  NpyArray a;
  a.dtype = h.dtype;
  a.shape = h.shape;
  const std::size_t item = dtypeSize(a.dtype), need = a.count() * item;
  const std::size_t have = size - h.dataOffset;
  if (have < need) {
    throw Error(src, "npy data is truncated: header says " + a.describe() + " (" +
                         std::to_string(need) + " bytes) but the file holds " +
                         std::to_string(have));
  }
  a.bytes.assign(data + h.dataOffset, data + h.dataOffset + need);
  if (h.bigEndian)
    for (std::size_t i = 0; i < a.count(); ++i)
      std::reverse(&a.bytes[i * item], &a.bytes[i * item] + item);
  if (h.fortranOrder && a.shape.size() > 1) a.bytes = fortranToC(a.bytes, a.shape, item);
  return a;
}

NpyArray readNpy(const std::string& path) {
  const auto bytes = readFileBytes(path);
  return parseNpy(bytes.data(), bytes.size(), path);
}

std::vector<std::uint8_t> encodeNpyHeader(DType dtype, const std::vector<std::size_t>& shape) {
  const auto& t = info(dtype);
  std::string descr = std::string(t.size == 1 ? "|" : "<") + t.kind + std::to_string(t.size);
  std::string shapeText = "(";
  for (std::size_t i = 0; i < shape.size(); ++i)
    shapeText += (i ? ", " : "") + std::to_string(shape[i]);
  if (shape.size() == 1) shapeText += ",";
  shapeText += ")";
  std::string header =
      "{'descr': '" + descr + "', 'fortran_order': False, 'shape': " + shapeText + ", }";
  // NumPy pads with spaces so that magic + length field + header is a multiple of 64, then '\n'.
  std::size_t prefix = 10;
  if (header.size() + 1 + prefix > 65535) prefix = 12;
  const std::size_t total = prefix + header.size() + 1;
  header.append((64 - total % 64) % 64, ' ');
  header.push_back('\n');
  std::vector<std::uint8_t> out;
  const char magic[] = "\x93NUMPY";
  out.insert(out.end(), magic, magic + 6);
  out.push_back(prefix == 10 ? 1 : 2);
  out.push_back(0);
  const std::size_t hl = header.size();
  out.push_back(hl & 0xff);
  out.push_back((hl >> 8) & 0xff);
  if (prefix == 12) {
    out.push_back((hl >> 16) & 0xff);
    out.push_back((hl >> 24) & 0xff);
  }
  out.insert(out.end(), header.begin(), header.end());
  return out;
}

std::vector<std::uint8_t> encodeNpy(DType dtype, const std::vector<std::size_t>& shape,
                                    const void* data) {
  std::vector<std::uint8_t> out = encodeNpyHeader(dtype, shape);
  std::size_t count = 1;
  for (auto s : shape)
    count *= s;
  const auto* p = static_cast<const std::uint8_t*>(data);
  if (count) out.insert(out.end(), p, p + count * dtypeSize(dtype));
  return out;
}

void writeNpy(const std::string& path, DType dtype, const std::vector<std::size_t>& shape,
              const void* data) {
  writeFileAtomic(path, encodeNpy(dtype, shape, data));
}

}  // namespace graspscope::io
