#!/usr/bin/env bash
# GSNet quality on held-out synthetic scenes (issue 8): ranking errors (point, view) and AP of
# the model's grasps, against the paper's uniform-sampling baseline (the same network with FPS
# seeds over all points instead of the graspable ones, Tab. 4).
#
#   scripts/gsnet_quality.sh DATASET_ROOT MODEL_DIR [SCENE]   (default: the test split's first)
set -euo pipefail
cd "$(dirname "$0")/.."
GS=build/bin/graspscope
DATA=$1
MODEL_DIR=$2
SCENE=${3:-$(sed -n 's/.*"test": \[\([0-9]*\).*/\1/p' "$DATA/splits.json")}
OUT=out/gsnet_quality
rm -rf "$OUT"
FRAMES=$(ls "$DATA/scenes/scene_$(printf %04d "$SCENE")/kinect/depth" | wc -l)
$GS train "$DATA" --out "$MODEL_DIR" --scenes "$SCENE" --evaluate
# AP without and with graspnet-baseline's model-free collision filter (GSNet's README reports
# the former).
for MODE in graspable uniform graspable_cd uniform_cd; do
  FLAG=""
  [[ $MODE == uniform* ]] && FLAG=--uniform-seeds
  [[ $MODE == *_cd ]] && FLAG="$FLAG --collision"
  for ((F = 0; F < FRAMES; F++)); do
    $GS -q detect "$DATA" --scene "$SCENE" --frame $F --model "$MODEL_DIR/model.pt" $FLAG \
      -o "$OUT/$MODE/bundles/$(printf %04d $F).npz" \
      --grasps "$OUT/$MODE/dump/scene_$(printf %04d "$SCENE")/kinect/$(printf %04d $F).npy"
  done
  echo "== $MODE seeds"
  $GS -q eval "$DATA" --dump "$OUT/$MODE/dump" --scenes "$SCENE" -o "$OUT/$MODE/results.json"
done
