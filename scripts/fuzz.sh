#!/usr/bin/env bash
# Builds the libFuzzer harnesses (clang, ASan + UBSan) in build-fuzz/ and runs each for SECONDS
# (default 10, what CI runs) on a copy of its seed corpus in tests/fuzz/corpus/<harness>/.
# New inputs the fuzzer finds go to out/fuzz/<harness>/corpus (never into the checked-in seeds);
# a crash leaves its input in out/fuzz/<harness>/ and fails the script.
#
#   scripts/fuzz.sh [SECONDS] [HARNESS...]     e.g. scripts/fuzz.sh 600 npy npz
#   GRASPSCOPE_FUZZ_RUNS=1000000 scripts/fuzz.sh 0 npy    a fixed number of inputs, no time limit
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_EACH=${1:-10}
shift || true
BUILD=${GRASPSCOPE_FUZZ_BUILD:-build-fuzz}
JOBS=${GRASPSCOPE_JOBS:-2}
# fuzz_weights links LibTorch, whose headers clang cannot compile: it comes from a GCC folder
# with libFuzzer through tests/fuzz/gcc_coverage_bridge.cpp.
GCC_BUILD=${GRASPSCOPE_FUZZ_GCC_BUILD:-build-fuzz-gcc}
HARNESSES=("$@")
want_gcc=0
if [[ ${#HARNESSES[@]} -eq 0 || " ${HARNESSES[*]} " == *" weights "* ]]; then want_gcc=1; fi
bash scripts/configure_hardening.sh "$BUILD"  # the same folder as scripts/test_hardening.sh
cmake --build "$BUILD" --target graspscope_fuzzers -j"$JOBS"
if [[ $want_gcc == 1 ]]; then
  bash scripts/configure_hardening.sh "$GCC_BUILD" gcc
  cmake --build "$GCC_BUILD" --target graspscope_fuzzers -j"$JOBS"
fi

harness_binary() {
  if [[ -x $BUILD/bin/fuzz_$1 ]]; then echo "$BUILD/bin/fuzz_$1"; else echo "$GCC_BUILD/bin/fuzz_$1"; fi
}
if [[ ${#HARNESSES[@]} -eq 0 ]]; then
  for exe in "$BUILD"/bin/fuzz_* "$GCC_BUILD"/bin/fuzz_*; do
    if [[ -x $exe ]]; then HARNESSES+=("${exe##*/fuzz_}"); fi
  done
fi
# Leaks count as failures; libFuzzer's own -detect_leaks is on by default under ASan.
SUPP=$PWD/tests/sanitizer
export ASAN_OPTIONS=${ASAN_OPTIONS:-abort_on_error=1:detect_leaks=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$SUPP/lsan.supp:print_suppressions=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1:suppressions=$SUPP/ubsan.supp}
limit=(-max_total_time="$SECONDS_EACH")
if [[ -n ${GRASPSCOPE_FUZZ_RUNS:-} ]]; then limit=(-runs="$GRASPSCOPE_FUZZ_RUNS"); fi
failed=()
printf '%-14s %12s %8s %8s %8s %s\n' harness execs exec/s edges corpus result
for h in "${HARNESSES[@]}"; do
  work=out/fuzz/$h
  mkdir -p "$work/corpus"
  log=$work/last_run.log
  result=ok
  # No LD_PRELOAD (test_hardening.sh preloads Mesa's driver for its render checks): GCC's ASan
  # runtime, which fuzz_weights links dynamically, aborts unless it comes first.
  if ! env -u LD_PRELOAD "$(harness_binary "$h")" "$work/corpus" "tests/fuzz/corpus/$h" "${limit[@]}" \
      -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=2048 -print_final_stats=1 \
      -artifact_prefix="$work/" >"$log" 2>&1; then
    failed+=("$h")
    result=FAILED
  fi
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  edges=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)
  printf '%-14s %12s %8s %8s %8s %s\n' "$h" "${execs:-?}" "${rate:-?}" "${edges:-?}" \
    "$(ls "$work/corpus" | wc -l)" "$result"
done
if [[ ${#failed[@]} -gt 0 ]]; then
  echo "fuzz: FAILED: ${failed[*]} (inputs and logs in out/fuzz/<harness>/)" >&2
  exit 1
fi
