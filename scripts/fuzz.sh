#!/usr/bin/env bash
# Builds the libFuzzer harnesses (clang, ASan + UBSan) in build-fuzz/ and runs each for SECONDS
# (default 10, what CI runs) on a copy of its seed corpus in tests/fuzz/corpus/<harness>/.
# New inputs the fuzzer finds go to out/fuzz/<harness>/corpus (never into the checked-in seeds);
# a crash leaves its input in out/fuzz/<harness>/ and fails the script.
#
#   scripts/fuzz.sh [SECONDS] [HARNESS...]     e.g. scripts/fuzz.sh 600 npy npz
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_EACH=${1:-10}
shift || true
BUILD=${GRASPSCOPE_FUZZ_BUILD:-build-fuzz}
JOBS=${JOBS:-$(nproc)}
if [[ ! -f $BUILD/CMakeCache.txt ]]; then
  cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=Release -DGRASPSCOPE_FUZZ=ON \
    -DGRASPSCOPE_BUILD_TESTS=OFF -DGRASPSCOPE_BUILD_BENCH=OFF \
    -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 >/dev/null
fi
cmake --build "$BUILD" --target graspscope_fuzzers -j"$JOBS"

HARNESSES=("$@")
if [[ ${#HARNESSES[@]} -eq 0 ]]; then
  for exe in "$BUILD"/bin/fuzz_*; do HARNESSES+=("${exe##*/fuzz_}"); done
fi
# Leaks count as failures; libFuzzer's own -detect_leaks is on by default under ASan.
export ASAN_OPTIONS=${ASAN_OPTIONS:-abort_on_error=1:detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
failed=()
printf '%-14s %12s %8s %8s\n' harness execs edges corpus
for h in "${HARNESSES[@]}"; do
  work=out/fuzz/$h
  mkdir -p "$work/corpus"
  log=$work/last_run.log
  if ! "$BUILD/bin/fuzz_$h" "$work/corpus" "tests/fuzz/corpus/$h" -max_total_time="$SECONDS_EACH" \
      -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=2048 -print_final_stats=1 \
      -artifact_prefix="$work/" >"$log" 2>&1; then
    failed+=("$h")
  fi
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  edges=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)
  printf '%-14s %12s %8s %8s\n' "$h" "${execs:-?}" "${edges:-?}" "$(ls "$work/corpus" | wc -l)"
done
if [[ ${#failed[@]} -gt 0 ]]; then
  echo "fuzz: FAILED: ${failed[*]} (inputs and logs in out/fuzz/<harness>/)" >&2
  exit 1
fi
