#!/usr/bin/env bash
# graspscope: bench/batch_costs.sh — per-frame cost of every batch verb, for the whole-dataset
# projections in docs/benchmarks.md and docs/cluster.md.
#   bench/batch_costs.sh BUILD/bin/graspscope WORK_DIR [RUNS]
# One synthetic scene of the README's default kind (6-8 objects, label spacing 12 mm, SDF 100)
# with 8 Kinect frames; each verb runs RUNS times (default 3) over those 8 frames as a whole
# process and the median is reported per frame (set-up included, so a 256-frame scene pays
# less per frame). synth is timed at 8 and 16 frames per camera: the difference is the cost of
# a frame, the rest the scene's (models, grasp and collision labels).
set -euo pipefail
GS=$1
T=$2
RUNS=${3:-3}
mkdir -p "$T"
median() { sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
# seconds CMD...: wall time of one run.
seconds() {
  local t0 t1
  t0=$(date +%s.%N)
  "$@" >/dev/null 2>&1
  t1=$(date +%s.%N)
  echo "$t1 - $t0" | bc -l
}
# cost NAME FRAMES PREP CMD...: median over RUNS, PREP (a shell snippet) before each run.
cost() {
  local name=$1 frames=$2 prep=$3 i
  shift 3
  local m
  m=$(for ((i = 0; i < RUNS; i++)); do
    eval "$prep"
    seconds "$@"
  done | median)
  printf '%-28s %8.3f s per run, %7.3f s per frame\n' "$name" "$m" "$(echo "$m / $frames" | bc -l)"
}
echo "load: $(uptime)"
cost "synth (1 scene, 8+8 frames)" 16 "rm -rf $T/s8" "$GS" -q synth --out "$T/s8" --frames 8 --seed 1
cost "synth (1 scene, 16+16 frames)" 32 "rm -rf $T/s16" "$GS" -q synth --out "$T/s16" --frames 16 --seed 1
DS=$T/s8
cost "graspness (8 frames)" 8 "rm -rf $DS/graspness" "$GS" -q graspness "$DS" --camera kinect
cost "detect --dump (8 frames)" 8 "rm -rf $T/dump" "$GS" -q detect "$DS" --camera kinect --collision --dump "$T/dump"
cost "eval (8 frames)" 8 "" "$GS" -q eval "$DS" --dump "$T/dump" --camera kinect -o "$T/eval/res.json"
cost "report (8 frames, 640 px)" 8 "" "$GS" -q report "$DS" --dump "$T/dump" --camera kinect -o "$T/report"
cost "render --all-frames (8)" 8 "" "$GS" -q render "$DS" --all-frames --camera kinect --color graspness -o "$T/render"
echo "load: $(uptime)"
