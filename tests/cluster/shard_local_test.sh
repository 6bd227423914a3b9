#!/usr/bin/env bash
# graspscope: tests/cluster/shard_local_test.sh — `--shard I/N` and `merge` with N = 3 shards
# run as parallel local processes: synth, graspness, eval, report, detect --dump and
# render --all-frames give exactly the files of an unsharded run; merge refuses a missing shard, mismatched parameters and mixed shard sets
# without touching its outputs; rerunning a shard is safe.
#   shard_local_test.sh BUILD/bin/graspscope WORK_DIR
set -euo pipefail
GS=$1
T=$2
source "$(dirname "$0")/cluster_fixture.sh"
rm -rf "$T"
mkdir -p "$T"

# shards VERB_ARGS...: the 3 shards at once, as 3 local processes; fails if any does.
shards() {
  local pids=() i
  for i in 0 1 2; do
    "$GS" -q "$@" --shard $i/3 &
    pids+=($!)
  done
  for i in "${pids[@]}"; do
    wait "$i" || fail "a shard of '$*' failed"
  done
}

echo "synth: unsharded, then 3 shards and merge"
"$GS" -q synth --out "$T/ds" "${SYNTH_FLAGS[@]}"
shards synth --out "$T/ds3" "${SYNTH_FLAGS[@]}"
[[ ! -e $T/ds3/splits.json ]] || fail "a synth shard wrote the dataset-level splits.json"
"$GS" -q merge "$T/ds3"
same "$T/ds" "$T/ds3"

echo "graspness: unsharded and 3 shards (no merge: per-frame files)"
"$GS" -q graspness "$T/ds" --camera kinect
shards graspness "$T/ds3" --camera kinect
same "$T/ds" "$T/ds3"

make_dump "$T/ds" "$T/dump"
EVAL=(eval "$T/ds" --dump "$T/dump" --camera kinect)

echo "eval: unsharded, then 3 shards and merge"
"$GS" -q "${EVAL[@]}" -o "$T/full/res.json" >/dev/null
shards "${EVAL[@]}" -o "$T/sharded/res.json"
[[ ! -e $T/sharded/res.json ]] || fail "an eval shard wrote results.json"
"$GS" -q merge "$T/sharded/res.json" >/dev/null
same "$T/full" "$T/sharded"

echo "merge refuses incomplete and mismatched shard sets, writing nothing"
before=$(sha256sum "$T/sharded/res.json" "$T/sharded/res_accuracy.npy")
M=$T/sharded/res_shards
mv "$M/shard-1-of-3.json" "$T/held-back.json"
expect_refusal "shard-1-of-3.json: is missing: shard 1/3 has not finished" \
  "$GS" merge "$T/sharded/res.json"
"$GS" -q "${EVAL[@]}" -o "$T/sharded/res.json" --shard 1/3 --top 10
expect_refusal "was run with different parameters: top is '10', in shard 0 '50'" \
  "$GS" merge "$T/sharded/res.json"
cp "$M/shard-0-of-3.json" "$M/shard-0-of-2.json"
expect_refusal "mixes shard sets of different sizes (N = 2, 3)" "$GS" merge "$T/sharded/res.json"
rm "$M/shard-0-of-2.json"
expect_refusal "has no shard manifests" "$GS" merge "$T/nowhere/res.json"
[[ $before == "$(sha256sum "$T/sharded/res.json" "$T/sharded/res_accuracy.npy")" ]] ||
  fail "a refused merge changed its outputs"

echo "rerunning a shard is safe"
"$GS" -q "${EVAL[@]}" -o "$T/sharded/res.json" --shard 1/3
"$GS" -q "${EVAL[@]}" -o "$T/sharded/res.json" --shard 1/3
"$GS" -q merge "$T/sharded/res.json" >/dev/null
same "$T/full" "$T/sharded"

echo "detect --dump and render --all-frames: unsharded and 3 shards (per-frame files, no merge)"
"$GS" -q detect "$T/ds" --camera kinect --collision --dump "$T/detect_full"
shards detect "$T/ds" --camera kinect --collision --dump "$T/detect_sharded"
same "$T/detect_full" "$T/detect_sharded"
"$GS" -q render "$T/ds" --all-frames --camera kinect --width 160 -o "$T/render_full"
shards render "$T/ds" --all-frames --camera kinect --width 160 -o "$T/render_sharded"
same "$T/render_full" "$T/render_sharded"
[[ $(ls "$T/render_sharded"/*.png | wc -l) == 6 ]] || fail "expected 6 pictures"

echo "report: unsharded, then 3 shards and merge"
"$GS" -q report "$T/ds" --dump "$T/dump" --camera kinect --width 160 -o "$T/report_full" >/dev/null
shards report "$T/ds" --dump "$T/dump" --camera kinect --width 160 -o "$T/report_sharded"
[[ ! -e $T/report_sharded/index.html ]] || fail "a report shard wrote index.html"
"$GS" -q merge "$T/report_sharded" >/dev/null
same "$T/report_full" "$T/report_sharded"
[[ $(ls "$T/report_sharded/frames"/*.png | grep -vc _row_) == 6 ]] || fail "expected 6 report pictures"
# Each frame's worst lost positions have their close-ups, drawn by the shards, linked by merge.
[[ $(ls "$T/report_sharded/frames"/*_row_*.png | wc -l) -ge 6 ]] || fail "expected close-ups"
grep -q '_row_' "$T/report_sharded/index.html" || fail "merge did not link the close-ups"

echo "PASS"
