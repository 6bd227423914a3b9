// graspscope: tests/fuzz/npy_fuzz.cpp — .npy images: header, dtypes, byte order, Fortran
// order, truncation; then every conversion a caller uses.
#include "io/formats/npy.h"
#include "tests/fuzz/fuzz_support.h"

GRASPSCOPE_FUZZ_TEXT()

void fuzzText(const std::string& text) {
  const auto* data = reinterpret_cast<const std::uint8_t*>(text.data());
  const graspscope::io::NpyArray a = graspscope::io::parseNpy(data, text.size(), "fuzz.npy");
  if (a.count() <= (1u << 16)) {
    (void)a.toDouble();
    (void)a.toFloat();
    (void)a.toInt64();
  }
  (void)a.describe();
}
