#!/usr/bin/env bash
# Set-up, build, and the paper's comparison: AFTSMC-DO against AFOTVSMC on
# Section IV's scenario, on the paper's model, the exact equations and the
# Bullet ground truth, written under renders/paper/ (compare.md is the table).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
build/cartpole validate --out renders/paper/validate
build/cartpole compare assets/scenarios/paper.toml --controllers aftsmc-do,afotvsmc \
  --plants paper,exact,bullet --out renders/paper --video
