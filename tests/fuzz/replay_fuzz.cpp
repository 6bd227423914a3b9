// graspscope: tests/fuzz/replay_fuzz.cpp — viewer replay scripts (JSON).
#include "io/formats/replay_script.h"
#include "tests/fuzz/fuzz_support.h"

GRASPSCOPE_FUZZ_TEXT()

void fuzzText(const std::string& text) {
  (void)graspscope::io::parseReplayScript(text, "fuzz.json");
}
