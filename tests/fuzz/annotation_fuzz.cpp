// graspscope: tests/fuzz/annotation_fuzz.cpp — annotation sidecars (JSON).
#include "io/annotation/annotation_sidecar.h"
#include "tests/fuzz/fuzz_support.h"

GRASPSCOPE_FUZZ_TEXT()

void fuzzText(const std::string& text) {
  (void)graspscope::io::parseAnnotationJson(text, "fuzz.json");
}
