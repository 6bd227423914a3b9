#!/usr/bin/env bash
# Sets up graspscope on Debian 12: installs the Debian packages it needs (only the missing ones),
# then configures and builds a Release tree in build/. Idempotent: a second run installs nothing
# and rebuilds only what changed. Run as root (or with sudo available) on a fresh machine.
set -euo pipefail
cd "$(dirname "$0")/.."

# The tested package set of ../shared/docs/toolchain.md. libopenblas0-pthread is not optional:
# without it LibTorch and Open3D fall back to the reference BLAS (about 15x slower).
PACKAGES=(
  build-essential cmake pkg-config git
  libeigen3-dev libopen3d-dev libpcl-dev libembree-dev
  libimgui-dev libglfw3-dev
  libegl-dev libgl-dev libgles-dev libegl1-mesa-dev libgbm-dev libgl1-mesa-dri mesa-utils xvfb xauth xdotool
  libpng-dev libstb-dev libmatio-dev libzip-dev
  libtorch-dev libopenblas0-pthread
  nlohmann-json3-dev libcli11-dev libgtest-dev libgmock-dev libbenchmark-dev
  pybind11-dev python3-dev python3-numpy python3-pytest
  libtbb-dev libnanoflann-dev libspdlog-dev libfmt-dev
  # graspscope serve: the HTTP library; its tests drive Debian's Chromium by WebDriver.
  libcpp-httplib-dev chromium chromium-driver python3-selenium
  slurm-wlm munge  # the cluster test (tests/cluster/slurm_local_test.sh): ~3.5 MB
  # The hardening phase (scripts/test_hardening.sh, scripts/fuzz.sh): clang with its ASan, UBSan
  # and libFuzzer runtimes, and llvm-symbolizer (llvm-14) so reports name files and lines.
  clang-14 libclang-rt-14-dev llvm-14
  # CI's format check (scripts/check_format.sh); packaging: .deb (dpkg-dev), pip into a venv.
  clang-format-14 dpkg-dev python3-pip python3-venv python3-setuptools python3-wheel
)

missing=()
for pkg in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$pkg")
  fi
done

if ((${#missing[@]})); then
  echo "setup: installing ${#missing[@]} missing Debian packages: ${missing[*]}"
  SUDO=""
  if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -q
  $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
else
  echo "setup: all ${#PACKAGES[@]} Debian packages already installed"
fi

JOBS=${GRASPSCOPE_JOBS:-2}
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DCMAKE_EXPORT_COMPILE_COMMANDS=ON
cmake --build build -j"$JOBS"
echo "setup: done; the CLI is build/bin/graspscope"
