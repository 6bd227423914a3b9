// graspscope: tests/io/formats/npy_test.cpp
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "engine/core/error.h"
#include "io/formats/atomic_file.h"
#include "io/formats/npy.h"

namespace graspscope::io {
namespace {

std::vector<std::uint8_t> handMade(const std::string& header, const std::vector<std::uint8_t>& data,
                                   int major = 1) {
  std::vector<std::uint8_t> out = {0x93, 'N', 'U', 'M', 'P', 'Y', static_cast<std::uint8_t>(major),
                                   0};
  const std::size_t n = header.size();
  out.push_back(n & 0xff);
  out.push_back((n >> 8) & 0xff);
  if (major >= 2) {
    out.push_back((n >> 16) & 0xff);
    out.push_back((n >> 24) & 0xff);
  }
  out.insert(out.end(), header.begin(), header.end());
  out.insert(out.end(), data.begin(), data.end());
  return out;
}

TEST(Npy, RoundTripsEveryDtype) {
  const double values[] = {0, 1, 2, 3, 4, 5};
  for (DType t : {DType::Bool, DType::Int8, DType::UInt8, DType::Int16, DType::UInt16, DType::Int32,
                  DType::UInt32, DType::Int64, DType::UInt64, DType::Float32, DType::Float64}) {
    std::vector<std::uint8_t> raw(6 * dtypeSize(t));
    for (int i = 0; i < 6; ++i) {
      const double v = t == DType::Bool ? (i % 2) : values[i];
      switch (t) {
        case DType::Float32: {
          float f = float(v);
          std::memcpy(&raw[i * 4], &f, 4);
          break;
        }
        case DType::Float64:
          std::memcpy(&raw[i * 8], &v, 8);
          break;
        default: {
          std::uint64_t u = std::uint64_t(v);
          std::memcpy(&raw[i * dtypeSize(t)], &u, dtypeSize(t));
        }
      }
    }
    const auto bytes = encodeNpy(t, {2, 3}, raw.data());
    EXPECT_EQ((bytes.size() - raw.size()) % 64, 0u) << "NumPy aligns the header to 64 bytes";
    const NpyArray a = parseNpy(bytes.data(), bytes.size(), "mem");
    EXPECT_EQ(a.dtype, t);
    EXPECT_EQ(a.shape, (std::vector<std::size_t>{2, 3}));
    const auto d = a.toDouble();
    EXPECT_EQ(d[5], t == DType::Bool ? 1.0 : 5.0) << dtypeName(t);
  }
}

TEST(Npy, HeaderMatchesNumpysOwnFormatting) {
  const double v[2] = {1, 2};
  const auto bytes = encodeNpy(DType::Float64, {2}, v);
  const std::size_t headerLen = bytes[8] | (bytes[9] << 8);
  EXPECT_EQ((10 + headerLen) % 64, 0u);
  const std::string header(bytes.begin() + 10, bytes.begin() + 10 + static_cast<long>(headerLen));
  const std::string dict = "{'descr': '<f8', 'fortran_order': False, 'shape': (2,), }";
  EXPECT_EQ(header.substr(0, dict.size()), dict);
  EXPECT_EQ(header.find_first_not_of(' ', dict.size()), headerLen - 1);
  EXPECT_EQ(header.back(), '\n');
  EXPECT_EQ(bytes.size(), 10 + headerLen + 16);
}

TEST(Npy, ReadsVersion2And3Headers) {
  const std::vector<std::uint8_t> data = {1, 0, 2, 0};
  for (int major : {2, 3}) {
    const auto bytes =
        handMade("{'descr': '<u2', 'fortran_order': False, 'shape': (2,), }\n", data, major);
    const NpyArray a = parseNpy(bytes.data(), bytes.size(), "v");
    EXPECT_EQ(a.toInt64(), (std::vector<std::int64_t>{1, 2}));
  }
}

TEST(Npy, FortranOrderIsTransposedToC) {
  // (2, 3) array [[1,2,3],[4,5,6]] stored column-major: 1 4 2 5 3 6
  std::vector<std::uint8_t> data;
  for (std::int32_t v : {1, 4, 2, 5, 3, 6})
    for (int b = 0; b < 4; ++b)
      data.push_back(static_cast<std::uint8_t>(v >> (8 * b)));
  const auto bytes = handMade("{'descr': '<i4', 'fortran_order': True, 'shape': (2, 3), }\n", data);
  const NpyArray a = parseNpy(bytes.data(), bytes.size(), "f");
  EXPECT_EQ(a.toInt64(), (std::vector<std::int64_t>{1, 2, 3, 4, 5, 6}));
}

TEST(Npy, BigEndianIsByteSwapped) {
  const auto bytes =
      handMade("{'descr': '>i2', 'fortran_order': False, 'shape': (1,), }\n", {0x01, 0x02});
  EXPECT_EQ(parseNpy(bytes.data(), bytes.size(), "b").toInt64()[0], 0x0102);
}

TEST(Npy, BadFilesGiveClearErrors) {
  const auto expectError = [](const std::vector<std::uint8_t>& bytes, const std::string& part) {
    try {
      parseNpy(bytes.data(), bytes.size(), "bad.npy");
      ADD_FAILURE() << "expected an error containing " << part;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
      EXPECT_EQ(e.path(), "bad.npy");
    }
  };
  expectError({1, 2, 3}, "not an .npy file");
  expectError(handMade("{'descr': '<f4', 'fortran_order': False, 'shape': (4, 3), }\n",
                       std::vector<std::uint8_t>(20)),
              "truncated: header says (4, 3) float32 (48 bytes) but the file holds 20");
  expectError(handMade("{'descr': '<U5', 'fortran_order': False, 'shape': (1,), }\n", {}),
              "unsupported npy dtype");
  expectError(handMade("{'descr': [('x', '<f4')], 'fortran_order': False, 'shape': (1,), }\n", {}),
              "structured");
  expectError(handMade("{'descr': '<f4', 'fortran_order': False, }\n", {}), "no 'shape'");
  auto v9 = handMade("{'descr': '<f4', 'fortran_order': False, 'shape': (), }\n", {0, 0, 0, 0});
  v9[6] = 9;
  expectError(v9, "unsupported npy format version 9");
}

// Found by tests/fuzz/npy_fuzz (UBSan: "1.81432e+31 is outside the range of representable
// values of type 'long'"): converting floats beyond the target's range was undefined.
TEST(Npy, ConversionsOfOutOfRangeFloatsSaturate) {
  const double values[] = {1.8e31, -1e30, std::nan(""), 2.7, -2.7, 1e300};
  const auto bytes = encodeNpy(DType::Float64, {6}, values);
  const NpyArray a = parseNpy(bytes.data(), bytes.size(), "a.npy");
  constexpr auto lo = std::numeric_limits<std::int64_t>::lowest();
  constexpr auto hi = std::numeric_limits<std::int64_t>::max();
  EXPECT_EQ(a.toInt64(), (std::vector<std::int64_t>{hi, lo, lo, 2, -2, hi}));
  const std::vector<float> f = a.toFloat();
  EXPECT_FLOAT_EQ(f[0], 1.8e31f);  // within float's range
  EXPECT_EQ(f[5], std::numeric_limits<float>::infinity());
  EXPECT_TRUE(std::isnan(f[2]));
  EXPECT_FLOAT_EQ(f[3], 2.7f);

  // The fuzzer's own input converts without a crash (and under UBSan without a report).
  const auto crash = io::readFileBytes(std::string(GRASPSCOPE_SOURCE_DIR) +
                                       "/tests/fuzz/regressions/npy_float_to_int64_overflow.npy");
  try {
    const NpyArray c = parseNpy(crash.data(), crash.size(), "crash.npy");
    (void)c.toInt64();
    (void)c.toFloat();
  } catch (const Error&) {
  }
}

}  // namespace
}  // namespace graspscope::io
