#!/usr/bin/env bash
# graspscope: tests/cluster/cluster_fixture.sh — what the shard tests share: a small synthetic
# dataset (2 scenes x 3 Kinect frames, so a block of 3 shards crosses a scene boundary and
# synth's first shard is empty), a ground-truth dump, and byte-for-byte comparisons.
# Source it with GS (the graspscope binary) set.

# The synth flags of the test dataset: small enough for seconds, with labels and SDFs.
SYNTH_FLAGS=(--scenes 2 --frames 3 --camera kinect --objects 3:3 --models 4
  --label-spacing 0.03 --sdf-dim 30 --seed 7)

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

# same A B: A and B hold the same files with the same bytes, shard manifests aside.
same() {
  diff -r -x shards -x '*_shards' "$1" "$2" >/dev/null || {
    diff -rq -x shards -x '*_shards' "$1" "$2" | head -20 >&2
    fail "$1 and $2 differ"
  }
}

# make_dump DATASET DUMP: every frame's ground-truth grasps as the prediction dump.
make_dump() {
  local s f
  for s in 0 1; do
    for f in 0 1 2; do
      "$GS" -q labels-to-grasps "$1" --scene $s --frame $f --camera kinect \
        -o "$(printf '%s/scene_%04d/kinect/%04d.npy' "$2" $s $f)" || fail "labels-to-grasps"
    done
  done
}

# expect_refusal TEXT CMD...: CMD exits 1 and prints TEXT.
expect_refusal() {
  local text=$1 out rc
  shift
  set +e
  out=$("$@" 2>&1)
  rc=$?
  set -e
  [[ $rc == 1 ]] || fail "expected exit 1 from '$*', got $rc: $out"
  [[ $out == *"$text"* ]] || fail "expected '$text' from '$*', got: $out"
}
