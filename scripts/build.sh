#!/usr/bin/env bash
# Set-up, then a Release build in build/ (or $CARTPOLE_BUILD_DIR).
# Extra arguments go to cmake's configure step, e.g. -DCARTPOLE_SANITIZE=ON.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
build_dir="${CARTPOLE_BUILD_DIR:-build}"
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build "$build_dir" -j"$(nproc)"
