#!/usr/bin/env bash
# Configures the instrumented build folder (default build-fuzz) once: clang-14 from Debian,
# GRASPSCOPE_FUZZ=ON (ASan + UBSan + libFuzzer coverage on every target, the libFuzzer main only
# in the harnesses), the test suites on, benchmarks and the Python module off (an instrumented
# module cannot be loaded by Debian's uninstrumented python3). Shared by scripts/test_hardening.sh
# and scripts/fuzz.sh so both use the same objects.
#
# `configure_hardening.sh BUILD gcc` configures the GCC folder (default build-fuzz-gcc) instead:
# the same flags with GCC's coverage hooks, for the one harness clang cannot compile
# (fuzz_weights: LibTorch), see tests/fuzz/gcc_coverage_bridge.cpp. Only its fuzz targets are
# built there, so the rest of the tree is configured but never compiled.
set -euo pipefail
cd "$(dirname "$0")/.."
COMPILER=${2:-clang}
if [[ $COMPILER == gcc ]]; then BUILD=${1:-build-fuzz-gcc}; else BUILD=${1:-build-fuzz}; fi
if [[ -f $BUILD/CMakeCache.txt ]]; then exit 0; fi
launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
compilers=(-DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14)
tests=ON
if [[ $COMPILER == gcc ]]; then
  compilers=(-DCMAKE_C_COMPILER=gcc -DCMAKE_CXX_COMPILER=g++)
  tests=OFF  # its objects call the coverage hooks: only executables with the bridge link
fi
cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=Release -DGRASPSCOPE_FUZZ=ON \
  -DGRASPSCOPE_BUILD_TESTS=$tests -DGRASPSCOPE_BUILD_BENCH=OFF -DGRASPSCOPE_BUILD_PYTHON=OFF \
  "${compilers[@]}" "${launcher[@]}" >/dev/null
