#!/usr/bin/env bash
# graspscope: bench/annotate_scene_bench.sh — `graspscope annotate-scene` on a synthetic scene of
# 8 objects (README's default labels, 4 Kinect frames, 1280x720): every object started 1 cm and
# 10 degrees off and snapped (ICP per object, the frame's normals once), then "write scene"
# (label images, meta, annotations of the 4 frames; the collision labels).
#   bench/annotate_scene_bench.sh BUILD/bin/graspscope WORK_DIR [RUNS]
# Medians over RUNS runs.
set -euo pipefail
GS=$(realpath "$1")
T=$2
RUNS=${3:-3}
HERE=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$T"
median() { sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
echo "load: $(uptime)"
if [ ! -d "$T/truth" ]; then
  "$GS" -q synth --out "$T/truth" --frames 4 --objects 8:8 --models 8 --camera kinect --seed 3
fi
PYTHONPATH=$(dirname "$GS")/../python /usr/bin/python3 "$HERE/annotate_scene_script.py" "$T/truth" "$T/script.json" --write
for ((i = 0; i < RUNS; i++)); do
  rm -rf "$T/work"
  cp -r "$T/truth" "$T/work"
  cam=$T/work/scenes/scene_0000/kinect
  rm -rf "$cam/annotations" "$cam/label" "$T/work/collision_label" "$T/work/scenes/scene_0000/object_id_list.txt"
  t0=$(date +%s.%N)
  "$GS" annotate-scene "$T/work" --scene 0 --camera kinect --script "$T/script.json" >"$T/run$i.txt" 2>/dev/null
  t1=$(date +%s.%N)
  echo "$t1 - $t0" | bc -l >"$T/wall$i.txt"
done
snaps=$(cat "$T"/run*.txt | grep '^snap:' | sed 's/.* \([0-9.]*\) ms$/\1/')
echo "snaps: $(echo "$snaps" | wc -l), median $(echo "$snaps" | median) ms, max $(echo "$snaps" | sort -g | tail -1) ms"
echo "first snap of each run (with the frame's normals): $(for f in "$T"/run*.txt; do grep -m1 '^snap:' "$f" | sed 's/.* \([0-9.]*\) ms$/\1/'; done | median) ms"
echo "write_scene images: $(grep -h '^write_scene' "$T"/run*.txt | sed 's/.*images \([0-9.]*\) s.*/\1/' | median) s"
echo "write_scene collision labels: $(grep -h '^write_scene' "$T"/run*.txt | sed 's/.*collision labels \([0-9.]*\) s.*/\1/' | median) s"
echo "whole run: $(cat "$T"/wall*.txt | median) s"
grep -h "^write_scene\|flagged" "$T/run0.txt"
echo "load: $(uptime)"
