#!/usr/bin/env bash
# The main job on the embedded default: renders headless PNGs into out/demo/ with no display
# and no GPU. Today that is the built-in table-top scene and, when ../shared is beside the
# checkout, the real GraspNet-1Billion frame.
set -euo pipefail
cd "$(dirname "$0")/.."
GS=build/bin/graspscope
OUT=${1:-out/demo}
mkdir -p "$OUT"
if [[ ! -x $GS ]]; then
  echo "demo: $GS is missing; run scripts/setup.sh first" >&2
  exit 1
fi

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
else
  echo "demo: no real frame at $REAL (../shared is not beside the checkout); rendered the built-in scene only"
fi
echo "demo: pictures in $OUT:"
ls -1 "$OUT"
