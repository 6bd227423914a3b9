#!/usr/bin/env bash
# The hardening phase of CI, after scripts/test.sh: one clang build folder (build-fuzz, every
# target compiled with ASan + UBSan and libFuzzer's coverage, see cmake/sanitizers.cmake) runs
# the engine and app tiers under the sanitizers, then every libFuzzer harness for SECONDS
# (default 10) through scripts/fuzz.sh. One folder serves both, so CI compiles the tree twice
# (plain + instrumented), not three times; fuzz.sh adds build-fuzz-gcc for fuzz_weights only
# (engine, gsnet and the LibTorch network with GCC's coverage hooks: clang cannot compile
# LibTorch's headers).
#
#   scripts/test_hardening.sh [SECONDS]      SECONDS=0 skips the fuzzers
#   GRASPSCOPE_HARDENING=all scripts/test_hardening.sh    every engine and app suite (local)
#
# .ci/run runs it after scripts/test.sh with the default: the engine and io suites only
# (graspscope_engine_tests: io readers, fuzz regressions, renderer on the mock backend;
# interaction; annotation), the issue's fallback, because the whole instrumented tree (CLI,
# viewer, app tier, synthetic-dataset suites) does not fit CI's 60 minutes on two cores
# (docs/benchmarks.md, "Hardening"). `all` builds and runs everything.
#
# Not instrumented here (they run in the plain build of scripts/test.sh): the render tier (Mesa's
# llvmpipe), the LibTorch network suite, the Python module and the Slurm cluster test.
set -euo pipefail
cd "$(dirname "$0")/.."
FUZZ_SECONDS=${1:-10}
BUILD=${GRASPSCOPE_FUZZ_BUILD:-build-fuzz}
JOBS=${GRASPSCOPE_JOBS:-2}
# Reports stop the test (halt_on_error): a passing suite means zero reports. Leaks count too;
# the few known ones in libraries we do not build are listed, with reasons, in lsan.supp.
SUPP=$PWD/tests/sanitizer
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$SUPP/lsan.supp:print_suppressions=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1:suppressions=$SUPP/ubsan.supp}
# Mesa's EGL driver (llvmpipe) is dlclosed by eglTerminate, and LeakSanitizer then reports its
# still-reachable allocations from "<unknown module>", which no suppression can name. Loaded up
# front it stays mapped, its memory stays reachable, and the CLI's renders report nothing.
MESA_DRIVER=/usr/lib/x86_64-linux-gnu/dri/swrast_dri.so
if [[ -f $MESA_DRIVER ]]; then export LD_PRELOAD=${LD_PRELOAD:+$LD_PRELOAD:}$MESA_DRIVER; fi
# Exported before the build: gtest_discover_tests runs each test binary once at build time.
bash scripts/configure_hardening.sh "$BUILD"
if [[ ${GRASPSCOPE_HARDENING:-ci} == all ]]; then
  cmake --build "$BUILD" -j"$JOBS"
  ctest --test-dir "$BUILD" --output-on-failure -j"$JOBS" -L 'engine|app'
else
  cmake --build "$BUILD" -j"$JOBS" --target graspscope_engine_tests graspscope_interaction_tests \
    graspscope_annotation_tests graspscope_fuzzers
  # Suites not built here appear as <target>_NOT_BUILT placeholders: left out on purpose.
  ctest --test-dir "$BUILD" --output-on-failure -j"$JOBS" -L engine -E '_NOT_BUILT$'
fi

if [[ $FUZZ_SECONDS != 0 ]]; then
  GRASPSCOPE_FUZZ_BUILD=$BUILD bash scripts/fuzz.sh "$FUZZ_SECONDS"
fi
echo "test_hardening: sanitizer tests and fuzzers passed"
