#!/usr/bin/env bash
# The main job on the embedded default: a small synthetic dataset in the GraspNet-1Billion
# layout (generated once into out/default-dataset, then reused), rendered headless into
# out/demo/ with no display and no GPU; plus the built-in table-top scene and, when ../shared
# is beside the checkout, the real GraspNet-1Billion frame.
set -euo pipefail
cd "$(dirname "$0")/.."
GS=build/bin/graspscope
OUT=${1:-out/demo}
mkdir -p "$OUT"
if [[ ! -x $GS ]]; then
  echo "demo: $GS is missing; run scripts/setup.sh first" >&2
  exit 1
fi

DATA=${GRASPSCOPE_DEFAULT_DATASET:-out/default-dataset}
# Resumable and deterministic: files already there are kept, so a second run only renders.
$GS synth --out "$DATA" --scenes 1 --frames 8 --objects 6:8 --seed 1
$GS -q labels-to-grasps "$DATA" --scene 0 --frame 0 --camera kinect -o "$OUT/synthetic_gt_grasps.npy"
$GS -q render "$DATA" --scene 0 --frame 0 --camera kinect --color rgb -o "$OUT/synthetic_sensor_rgb.png"
$GS -q render "$DATA" --scene 0 --frame 0 --camera kinect --color label -o "$OUT/synthetic_sensor_objects.png"
# The top 50 after grasp NMS, at most 10 per object as the evaluator caps them (else they pile
# up on the largest object), coloured by the friction mu that closes each grasp.
$GS -q render "$DATA" --scene 0 --frame 0 --camera kinect --view fit --color label \
  --grasps "$OUT/synthetic_gt_grasps.npy" --top 50 --per-object 10 --grasp-color friction \
  -o "$OUT/synthetic_top50_grasps.png"
$GS -q render "$DATA" --scene 0 --frame 4 --camera realsense --color rgb -o "$OUT/synthetic_realsense_rgb.png"
$GS -q render "$DATA" --scene 0 --frame 0 --camera kinect --color graspness -o "$OUT/synthetic_gt_graspness.png"
# GSNet (the small model shipped in assets/models, trained on other synthetic scenes) next to
# the ground truth: predicted graspness, then every frame detected and evaluated with verdicts.
# Its 50 best grasps after grasp NMS and the collision filter, as `detect --collision` keeps
# them (without NMS the top 50 are near-duplicates on the single best object).
$GS -q render "$DATA" --scene 0 --frame 0 --camera kinect --model default --color graspness_pred --view fit \
  --range 0:1 --point-size 3 --nms --collision --top 50 -o "$OUT/synthetic_pred_graspness.png"
for F in 0 1 2 3 4 5 6 7; do
  $GS -q detect "$DATA" --scene 0 --frame $F --camera kinect --collision \
    -o "$OUT/gsnet_bundles/$(printf %04d $F).npz" --grasps "$OUT/gsnet_dump/scene_0000/kinect/$(printf %04d $F).npy"
done
$GS -q report "$DATA" --dump "$OUT/gsnet_dump" --camera kinect -o "$OUT/gsnet_report"

$GS render builtin:tabletop --color rgb -o "$OUT/tabletop_rgb.png" --save-view "$OUT/tabletop_view.json"
$GS -q render builtin:tabletop --color height --colormap viridis -o "$OUT/tabletop_height.png"
$GS -q render builtin:tabletop --color label -o "$OUT/tabletop_label.png"

REAL=../shared/data/graspnet-baseline
LABEL=../shared/data/anygrasp_sdk/seg_mask.png
if [[ -d $REAL ]]; then
  $GS -q render "$REAL" --view sensor --color rgb --point-size 1 -o "$OUT/real_sensor_rgb.png"
  $GS -q render "$REAL" --view orbit --color rgb -o "$OUT/real_orbit_rgb.png"
  $GS -q render "$REAL" --view orbit --color height --colormap turbo --range=-0.01:0.25 -o "$OUT/real_orbit_height.png"
  if [[ -f $LABEL ]]; then
    $GS -q render "$REAL" --label "$LABEL" --view sensor --color label -o "$OUT/real_sensor_label.png"
  fi
  # Grasps on the real frame, framed on the objects and grippers: the shared collision
  # fixture's grasps with graspnet-baseline's collision verdict (collided ones in yellow), and
  # GSNet's own detections with the shipped model (trained on synthetic scenes only).
  FIX=../shared/data/fixtures/collision_grasps_1024.npy
  if [[ -f $FIX ]]; then
    $GS -q render "$REAL" --view fit --color rgb --grasps "$FIX" --show-collided --nms --top 50 \
      -o "$OUT/real_collision_verdicts.png"
  fi
  $GS -q detect "$REAL" --collision -o "$OUT/real_gsnet_bundle.npz" --grasps "$OUT/real_gsnet_grasps.npy"
  $GS -q render "$REAL" --view fit --color rgb --grasps "$OUT/real_gsnet_grasps.npy" --nms --top 50 \
    -o "$OUT/real_gsnet_grasps.png"
else
  echo "demo: no real frame at $REAL (../shared is not beside the checkout); rendered the built-in scene only"
fi
echo "demo: pictures in $OUT:"
ls -1 "$OUT"
