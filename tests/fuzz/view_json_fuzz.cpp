// graspscope: tests/fuzz/view_json_fuzz.cpp — view specs and saved view states (JSON).
#include "io/formats/view_spec_json.h"
#include "tests/fuzz/fuzz_support.h"

GRASPSCOPE_FUZZ_TEXT()

void fuzzText(const std::string& text) {
  // Each parser on its own: one refusing the text must not hide another's crash.
  try {
    (void)graspscope::io::viewSpecFromJson(text, "fuzz.json");
  } catch (const graspscope::Error&) {
  }
  try {
    (void)graspscope::io::viewStateFromJson(text, "fuzz.json");
  } catch (const graspscope::Error&) {
  }
  (void)graspscope::io::displayStateFromJson(text, "fuzz.json");
}
