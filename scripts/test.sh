#!/usr/bin/env bash
# Runs the whole test suite (engine, render and app tiers) of an already set-up tree.
# Render tests run headless on EGL: Mesa llvmpipe without a GPU, the GPU with one.
set -euo pipefail
cd "$(dirname "$0")/.."
if [[ ! -x build/bin/graspscope ]]; then
  echo "test: build/bin/graspscope is missing; run scripts/setup.sh first" >&2
  exit 1
fi
cmake --build build -j"${GRASPSCOPE_JOBS:-2}"
ctest --test-dir build --output-on-failure -j"${GRASPSCOPE_JOBS:-2}" "$@"
