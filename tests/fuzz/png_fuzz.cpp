// graspscope: tests/fuzz/png_fuzz.cpp — PNG images as colour, depth, label and mask files are
// read (libpng: 8/16-bit, grey, palette, alpha, interlaced).
#include "io/formats/png_io.h"
#include "tests/fuzz/fuzz_support.h"

GRASPSCOPE_FUZZ_FILE(".png")

void fuzzFile(const std::string& path) {
  (void)graspscope::io::readPng(path);
}
