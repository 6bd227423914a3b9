// graspscope: tests/fuzz/fuzz_support.h — the shared body of every libFuzzer harness.
//
// A harness defines `void fuzzFile(const std::string& path)` (or fuzzText) that opens the input
// the way graspscope does. The contract under test is the project's: damaged input throws
// graspscope::Error (a message naming the file) and nothing else. Any other exception escaping
// (std::bad_alloc from a size read out of a header, std::out_of_range, ...) would surface as an
// "internal error" in the CLI, so it is left uncaught here and libFuzzer reports it as a crash.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "engine/core/error.h"

namespace graspscope::fuzz {

/// A file per process that holds the current input: most readers take a path (libzip, matio,
/// libpng, Open3D and PCL read files), and readers keyed on the extension need the right one.
inline const std::string& scratchPath(const char* extension) {
  static const std::string path = [extension] {
    const char* dir = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
    return std::string(dir) + "/graspscope_fuzz_" + std::to_string(getpid()) + extension;
  }();
  return path;
}

inline void writeScratch(const std::string& path, const std::uint8_t* data, std::size_t size) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) __builtin_trap();  // the harness itself is broken: say so loudly
  if (size && std::fwrite(data, 1, size, f) != size) __builtin_trap();
  std::fclose(f);
}

}  // namespace graspscope::fuzz

/// Defines LLVMFuzzerTestOneInput over a file with `extension`; the body calls
/// fuzzFile(path), which may throw graspscope::Error (and the listed extra types).
#define GRASPSCOPE_FUZZ_FILE(extension)                                               \
  void fuzzFile(const std::string& path);                                             \
  extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) { \
    const std::string& path = graspscope::fuzz::scratchPath(extension);               \
    graspscope::fuzz::writeScratch(path, data, size);                                 \
    try {                                                                             \
      fuzzFile(path);                                                                 \
    } catch (const graspscope::Error&) {                                              \
    }                                                                                 \
    return 0;                                                                         \
  }

/// Defines LLVMFuzzerTestOneInput over text; the body calls fuzzText(text).
#define GRASPSCOPE_FUZZ_TEXT()                                                        \
  void fuzzText(const std::string& text);                                             \
  extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) { \
    try {                                                                             \
      fuzzText(std::string(reinterpret_cast<const char*>(data), size));               \
    } catch (const graspscope::Error&) {                                              \
    }                                                                                 \
    return 0;                                                                         \
  }
