// graspscope: tests/fuzz/gripper_spec_fuzz.cpp — gripper specifications (JSON).
#include "io/formats/grasp_files.h"
#include "tests/fuzz/fuzz_support.h"

GRASPSCOPE_FUZZ_TEXT()

void fuzzText(const std::string& text) {
  (void)graspscope::io::parseGripperSpec(text, "fuzz.json");
}
