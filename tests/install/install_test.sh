#!/usr/bin/env bash
# An install needs no build tree: `cmake --install` into a prefix, the prefix moved elsewhere,
# then the CLI and the Python package run from / (plugins and the shipped model found relative
# to the binaries, no build path in any installed file). Then `pip install
# --no-build-isolation .` into a venv with --system-site-packages, used from / the same way.
#   install_test.sh BUILD_DIR SOURCE_DIR OUT_DIR [pip]
set -euo pipefail
BUILD=$1 SOURCE=$2 OUT=$3 PIP=${4:-}
rm -rf "$OUT" && mkdir -p "$OUT"
cmake --install "$BUILD" --prefix "$OUT/prefix" > "$OUT/install.log"
mv "$OUT/prefix" "$OUT/moved"
P=$OUT/moved
if grep -rl --binary-files=binary "$BUILD" "$P" > "$OUT/build_paths.txt"; then
  echo "install_test: installed files name the build tree:"; cat "$OUT/build_paths.txt"; exit 1
fi
check() {  # $1: the CLI, $2: python, $3: PYTHONPATH or ""
  (cd / && "$1" render builtin:tabletop --width 160 --height 120 -o "$OUT/t.png" && test -s "$OUT/t.png")
  (cd / && env -u GRASPSCOPE_PLUGIN_DIR -u GRASPSCOPE_DATA_DIR ${3:+PYTHONPATH=$3} "$2" -c '
import numpy, graspscope
pts = numpy.random.default_rng(0).uniform(0, 0.3, (5000, 3)) + [0, 0, 0.5]
assert graspscope.render(pts, width=32, height=24).shape == (24, 32, 3)
d = graspscope.detect(pts, points=2048)
assert d["point_clouds"].shape == (1, 2048, 3), d["point_clouds"].shape
assert "/share/graspscope/models/" in d["info"]["model"], d["info"]["model"]
print("python ok:", graspscope.__file__)')
}
check "$P/bin/graspscope" /usr/bin/python3 "$P/lib/python3/dist-packages"
echo "install_test: the moved prefix works"
if [[ $PIP == pip ]]; then
  /usr/bin/python3 -m venv --system-site-packages "$OUT/venv"
  (cd "$SOURCE" && GRASPSCOPE_BUILD_DIR=$BUILD "$OUT/venv/bin/pip" install -q --no-build-isolation .) \
    > "$OUT/pip.log" 2>&1 || { tail -30 "$OUT/pip.log"; exit 1; }
  check "$P/bin/graspscope" "$OUT/venv/bin/python" ""
  echo "install_test: pip install works"
fi
