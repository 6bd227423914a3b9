#!/usr/bin/env bash
# graspscope: bench/compare_bench.sh — `graspscope compare` of two full-benchmark results (issue
# 27: 90 scenes × 256 frames ≤ 60 s and ≤ 2 GB on one node): the inputs from
# bench_compare_inputs, then compare with and without the grasp-by-grasp matching, and the
# report (-o, 8 frames drawn), each timed with its peak memory (GNU time's maximum RSS).
#   bench/compare_bench.sh BUILD_DIR WORK_DIR [SCENES=90] [FRAMES=256] [GRASPS=128]
set -euo pipefail
B=$1
T=$2
SCENES=${3:-90}
FRAMES=${4:-256}
GRASPS=${5:-128}
echo "load: $(uptime)"
if [ ! -f "$T/b.json" ]; then
  /usr/bin/time -f "inputs: %e s, %M KB" "$B/bin/bench_compare_inputs" "$T" "$SCENES" "$FRAMES" "$GRASPS"
fi
du -sh "$T/a.json" "$T/dump_a" "$T/a_verdicts" 2>/dev/null || true
run() {
  local name=$1
  shift
  /usr/bin/time -f "$name: %e s wall, %U s user, %M KB max RSS" "$B/bin/graspscope" -q "$@" >/dev/null
}
run "compare --no-grasps" compare "$T/a.json" "$T/b.json" --no-grasps --json "$T/c0.json"
run "compare (grasp by grasp)" compare "$T/a.json" "$T/b.json" --json "$T/c.json"
echo "load: $(uptime)"
