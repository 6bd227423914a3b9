// graspscope: tests/fuzz/gcc_coverage_bridge.cpp — libFuzzer's coverage feedback for code that
// only GCC compiles (the LibTorch network: Debian's LibTorch headers do not compile with clang,
// see engine/CMakeLists.txt).
//
// GCC has no -fsanitize=fuzzer, but it has -fsanitize-coverage=trace-pc (a call to
// __sanitizer_cov_trace_pc in every basic block) and trace-cmp (the comparison hooks libFuzzer
// implements). libFuzzer 14's own __sanitizer_cov_trace_pc only prints "no longer supported",
// so the build links a copy of libFuzzer in which that symbol is weak (tests/fuzz/CMakeLists.txt)
// and this file defines it: AFL's edge hashing (previous block ^ this block) into a 64 Ki map of
// 8-bit counters, registered with libFuzzer as one module of inline counters. Its "PC table"
// holds the map's slot numbers, not addresses, so libFuzzer's `cov:` counts distinct hashed
// edges (an undercount when two edges collide in the map) and -print_pcs / -print_coverage
// would print slot numbers; nothing else in libFuzzer reads them.
#include <cstddef>
#include <cstdint>

extern "C" void __sanitizer_cov_8bit_counters_init(std::uint8_t* begin, std::uint8_t* end);
extern "C" void __sanitizer_cov_pcs_init(const std::uintptr_t* begin, const std::uintptr_t* end);

namespace {

constexpr std::size_t kMapSize = std::size_t{1} << 16;
alignas(64) std::uint8_t edgeCounters[kMapSize];
// libFuzzer's table entries are (PC, flags) pairs; flags 0: no entry is a function entry, so
// libFuzzer never tries to symbolise a slot number as a new function.
std::uintptr_t slotTable[2 * kMapSize];
// Per thread: LibTorch's OpenMP workers run instrumented code (the sparse convolution) too.
__thread std::uintptr_t previousBlock;

// Runs before main (libFuzzer reads its modules when it starts).
__attribute__((constructor)) void registerEdgeMap() {
  for (std::size_t i = 0; i < kMapSize; ++i)
    slotTable[2 * i] = i + 1;
  __sanitizer_cov_8bit_counters_init(edgeCounters, edgeCounters + kMapSize);
  __sanitizer_cov_pcs_init(slotTable, slotTable + 2 * kMapSize);
}

}  // namespace

/// Called by GCC's -fsanitize-coverage=trace-pc at the start of every basic block. Racy
/// increments from several threads only blur a counter, which libFuzzer tolerates.
extern "C" __attribute__((no_sanitize_address, no_sanitize_undefined, no_sanitize_coverage)) void
__sanitizer_cov_trace_pc() {
  const auto pc = reinterpret_cast<std::uintptr_t>(__builtin_return_address(0));
  // Fibonacci hashing: block addresses differ in their low bits, the map index needs all 16.
  const std::uintptr_t block = (pc * 0x9E3779B97F4A7C15ull) >> 48;
  ++edgeCounters[(block ^ previousBlock) & (kMapSize - 1)];
  // Shifted, so that A→B and B→A (and a block's loop onto itself) land in different slots.
  previousBlock = block >> 1;
}

/// GCC's trace-cmp also hooks floating-point comparisons, which libFuzzer (clang never emits
/// them) does not define; they carry no byte pattern worth replaying into an input.
extern "C" __attribute__((no_sanitize_coverage)) void __sanitizer_cov_trace_cmpf(float, float) {}
extern "C" __attribute__((no_sanitize_coverage)) void __sanitizer_cov_trace_cmpd(double, double) {}
