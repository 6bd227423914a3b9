// graspscope: tests/fuzz/sdf_fuzz.cpp — dex-net textured.sdf grids (text).
#include "io/formats/sdf_file.h"
#include "tests/fuzz/fuzz_support.h"

GRASPSCOPE_FUZZ_FILE(".sdf")

void fuzzFile(const std::string& path) {
  (void)graspscope::io::readSdf(path);
}
