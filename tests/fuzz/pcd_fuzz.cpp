// graspscope: tests/fuzz/pcd_fuzz.cpp — PCD clouds (header checks, then the PCL plugin).
#include "io/formats/cloud_files.h"
#include "tests/fuzz/fuzz_support.h"

GRASPSCOPE_FUZZ_FILE(".pcd")

void fuzzFile(const std::string& path) {
  (void)graspscope::io::readPcd(path);
}
