#!/usr/bin/env bash
# graspscope: bench/explain_bench.sh — `graspscope explain` of one grasp as a whole process: load
# the scene's models, evaluate the frame, explain the row, and (with -o) draw the picture.
#   bench/explain_bench.sh BUILD/bin/graspscope WORK_DIR [RUNS]
# Two scenes: the eval_parity fixture (5 models, 64³ SDFs) and a synthetic scene of the README's
# default kind (SDF dim 100) with GSNet-style detect dumps. The median over RUNS runs per row.
set -euo pipefail
GS=$(realpath "$1")
T=$2
RUNS=${3:-5}
HERE=$(cd "$(dirname "$0")/.." && pwd)
PARITY=$HERE/../shared/data/fixtures/eval_parity
mkdir -p "$T"
median() { sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
seconds() {
  local t0 t1
  t0=$(date +%s.%N)
  "$@" >/dev/null 2>&1
  t1=$(date +%s.%N)
  echo "$t1 - $t0" | bc -l
}
# row NAME DATASET DUMP ROW [EXTRA...]: the median wall time of RUNS runs.
row() {
  local name=$1 ds=$2 dump=$3 r=$4 i
  shift 4
  local m
  m=$(for ((i = 0; i < RUNS; i++)); do
    seconds "$GS" explain "$ds" --dump "$dump" --scene 0 --frame 0 --row "$r" "$@"
  done | median)
  printf '%-44s %6.3f s\n' "$name row $r $*" "$m"
}
echo "load: $(uptime)"
if [ ! -d "$T/ds" ]; then
  "$GS" -q synth --out "$T/ds" --frames 1 --seed 1
  "$GS" -q detect "$T/ds" --camera kinect --collision --dump "$T/dump"
fi
for r in 5 288 436; do
  row "parity (pert dump)" "$PARITY/dataset" "$PARITY/dumps/pert" "$r" --json "$T/x.json"
  row "parity (pert dump)" "$PARITY/dataset" "$PARITY/dumps/pert" "$r" -o "$T/x.png"
done
for r in 0 10 100; do
  row "synthetic scene (detect dump)" "$T/ds" "$T/dump" "$r" --json "$T/x.json"
  row "synthetic scene (detect dump)" "$T/ds" "$T/dump" "$r" -o "$T/x.png"
done
"$GS" explain "$T/ds" --dump "$T/dump" --scene 0 --frame 0 --row 0 --json - 2>/dev/null | grep -A1 '"seconds"'
echo "load: $(uptime)"
