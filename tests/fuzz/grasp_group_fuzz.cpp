// graspscope: tests/fuzz/grasp_group_fuzz.cpp — GraspGroup rows (N, 17) as graspnetAPI saves
// them: shapes, dtypes, non-finite values.
#include "io/formats/grasp_files.h"
#include "tests/fuzz/fuzz_support.h"

GRASPSCOPE_FUZZ_FILE(".npy")

void fuzzFile(const std::string& path) {
  (void)graspscope::io::readGraspGroup(path);
}
