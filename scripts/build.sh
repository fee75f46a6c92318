#!/usr/bin/env bash
# Set-up, then a Release build in build/ (or $CARTPOLE_BUILD_DIR).
# Extra arguments go to cmake's configure step, e.g. -DCARTPOLE_SANITIZE=ON.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
build_dir="${CARTPOLE_BUILD_DIR:-build}"
# Configure a new build folder, or when asked to change it; a configured
# Release folder needs no configure step: the build reruns it itself when
# a CMakeLists.txt changes (~0.7 s saved on every paper.sh).
if [ "$#" -gt 0 ] || ! grep -qx 'CMAKE_BUILD_TYPE:STRING=Release' "$build_dir/CMakeCache.txt" 2>/dev/null; then
  cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
fi
cmake --build "$build_dir" -j"$(nproc)"
