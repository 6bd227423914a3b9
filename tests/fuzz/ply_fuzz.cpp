// graspscope: tests/fuzz/ply_fuzz.cpp — PLY clouds (header checks, then the Open3D plugin).
#include "io/formats/cloud_files.h"
#include "tests/fuzz/fuzz_support.h"

GRASPSCOPE_FUZZ_FILE(".ply")

void fuzzFile(const std::string& path) {
  (void)graspscope::io::readPly(path);
}
