#!/usr/bin/env bash
# Set-up, build, the whole GoogleTest suite through ctest, then the Python
# module's tests: both always run, and the script fails if either failed.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh "$@"
build_dir="${CARTPOLE_BUILD_DIR:-build}"
failed=0
ctest --test-dir "$build_dir" --output-on-failure -j"$(nproc)" -E "^Python\.pytest$" || failed=1
# The Python module's tests (ctest runs them too, as Python.pytest).
if [ -d "$build_dir/python/cartpole_smc" ]; then
  PYTHONPATH="$build_dir/python" CARTPOLE_BUILD_DIR="$build_dir" MPLBACKEND=Agg PYTHONDONTWRITEBYTECODE=1 \
    /usr/bin/python3 -m pytest -q -p no:cacheprovider tests/python || failed=1
fi
exit "$failed"
