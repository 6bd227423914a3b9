#!/usr/bin/env bash
# graspscope: bench/import_capture_bench.sh — `graspscope import-capture` as a whole process:
# read, convert and check each frame, find the support plane, write the camera folder.
#   bench/import_capture_bench.sh BUILD/bin/graspscope WORK_DIR [RUNS]
# The real Kinect frame of ../shared (1280x720) as one frame, and as sequences of 16 and 64
# frames (the same frame with identity poses: each frame's own plane check runs too). The
# median over RUNS runs per row.
set -euo pipefail
GS=$(realpath "$1")
T=$2
RUNS=${3:-3}
HERE=$(cd "$(dirname "$0")/.." && pwd)
F=$HERE/../shared/data/graspnet-baseline
mkdir -p "$T"
median() { sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
poses() {  # N identity camera poses as an (N, 4, 4) .npy
  /usr/bin/python3 -c "import numpy as np, sys; np.save(sys.argv[2], np.tile(np.eye(4), (int(sys.argv[1]), 1, 1)))" "$1" "$2"
}
row() {
  local n=$1 i args=()
  for ((i = 0; i < n; i++)); do args+=(--color "$F/color.png" --depth "$F/depth.png"); done
  [ "$n" -gt 1 ] && poses "$n" "$T/poses_$n.npy" && args+=(--camera-poses "$T/poses_$n.npy")
  local m
  m=$(for ((i = 0; i < RUNS; i++)); do
    rm -rf "$T/ds"
    local t0 t1
    t0=$(date +%s.%N)
    "$GS" -q import-capture "${args[@]}" --intrinsics "$F/meta.mat" --dataset "$T/ds" --scene 0 \
      --camera kinect >/dev/null 2>&1
    t1=$(date +%s.%N)
    echo "$t1 - $t0" | bc -l
  done | median)
  printf '%3d frame(s): %6.2f s, %5.3f s per frame\n' "$n" "$m" "$(echo "$m / $n" | bc -l)"
}
echo "load: $(uptime)"
for n in 1 16 64; do row "$n"; done
echo "load: $(uptime)"
