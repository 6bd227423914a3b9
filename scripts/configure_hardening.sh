#!/usr/bin/env bash
# Configures the instrumented build folder (default build-fuzz) once: clang-14 from Debian,
# GRASPSCOPE_FUZZ=ON (ASan + UBSan + libFuzzer coverage on every target, the libFuzzer main only
# in the harnesses), the test suites on, benchmarks and the Python module off (an instrumented
# module cannot be loaded by Debian's uninstrumented python3). Shared by scripts/test_hardening.sh
# and scripts/fuzz.sh so both use the same objects.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build-fuzz}
if [[ -f $BUILD/CMakeCache.txt ]]; then exit 0; fi
launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=Release -DGRASPSCOPE_FUZZ=ON \
  -DGRASPSCOPE_BUILD_TESTS=ON -DGRASPSCOPE_BUILD_BENCH=OFF -DGRASPSCOPE_BUILD_PYTHON=OFF \
  -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 "${launcher[@]}" >/dev/null
