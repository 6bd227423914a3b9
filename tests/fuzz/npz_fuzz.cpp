// graspscope: tests/fuzz/npz_fuzz.cpp — .npz archives (libzip): the directory, stored and
// deflated members, and each member's .npy image.
#include "io/formats/npz.h"
#include "tests/fuzz/fuzz_support.h"

GRASPSCOPE_FUZZ_FILE(".npz")

void fuzzFile(const std::string& path) {
  const graspscope::io::NpzReader reader(path);
  for (const std::string& name : reader.names())
    if (reader.has(name)) (void)reader.read(name);
}
