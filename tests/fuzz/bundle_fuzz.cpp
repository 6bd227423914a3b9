// graspscope: tests/fuzz/bundle_fuzz.cpp — GSNet prediction bundles (.npz of end_points).
#include "io/formats/prediction_bundle.h"
#include "tests/fuzz/fuzz_support.h"

GRASPSCOPE_FUZZ_FILE(".npz")

void fuzzFile(const std::string& path) {
  (void)graspscope::io::readPredictionBundle(path);
}
