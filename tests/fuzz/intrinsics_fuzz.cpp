// graspscope: tests/fuzz/intrinsics_fuzz.cpp — camera intrinsics (JSON) of import-capture.
#include "io/formats/intrinsics_file.h"
#include "tests/fuzz/fuzz_support.h"

GRASPSCOPE_FUZZ_TEXT()

void fuzzText(const std::string& text) {
  (void)graspscope::io::parseIntrinsicsJson(text, "fuzz.json");
}
