#!/usr/bin/env bash
# Installs build/graspscope_*.deb (cpack -G DEB) into a fresh Debian 12 chroot made with
# debootstrap, then runs the CLI and imports the Python package from / inside it: the check that
# the package needs nothing of the build tree. Run as root; needs debootstrap and Debian's
# mirror. Prints the seconds `apt-get install ./graspscope_*.deb` took.
#   scripts/test_deb_install.sh [CHROOT_DIR]   (default /var/tmp/graspscope-deb12; kept for reuse)
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=${1:-/var/tmp/graspscope-deb12}
DEB=$(ls -t build/graspscope_*.deb 2>/dev/null | head -1 || true)
if [[ -z $DEB ]]; then
  echo "test_deb_install: no build/graspscope_*.deb; run (cd build && cpack -G DEB) first" >&2
  exit 1
fi
if [[ ! -x $ROOT/usr/bin/apt-get ]]; then
  echo "test_deb_install: debootstrap bookworm into $ROOT"
  debootstrap --variant=minbase bookworm "$ROOT" http://deb.debian.org/debian > "$ROOT.log" 2>&1 ||
    { tail -20 "$ROOT.log" >&2; exit 1; }
fi
for fs in proc sys dev; do
  mountpoint -q "$ROOT/$fs" || mount --bind "/$fs" "$ROOT/$fs"
done
trap 'for fs in dev sys proc; do umount -l "$ROOT/$fs" 2>/dev/null || true; done' EXIT
cp "$DEB" "$ROOT/tmp/"
name=$(basename "$DEB")
chroot "$ROOT" apt-get update -q > /dev/null
start=$(date +%s.%N)
chroot "$ROOT" env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends \
  "/tmp/$name" > "$ROOT/tmp/install.log" 2>&1 || { tail -30 "$ROOT/tmp/install.log" >&2; exit 1; }
end=$(date +%s.%N)
echo "test_deb_install: apt-get install ./$name took $(echo "$end - $start" | bc) s"
chroot "$ROOT" sh -c 'cd / && graspscope --version &&
  graspscope render builtin:tabletop -o /tmp/t.png && test -s /tmp/t.png &&
  python3 -c "import graspscope, numpy; print(\"python:\", graspscope.__version__, graspscope.__file__);
d = graspscope.detect(numpy.random.default_rng(0).uniform(0, 0.3, (5000, 3)) + [0, 0, 0.5]);
print(\"detect:\", d[\"point_clouds\"].shape)"'
echo "test_deb_install: ok"
