#!/usr/bin/env bash
# Set-up, build, and the paper's comparison: AFTSMC-DO against AFOTVSMC on
# Section IV's scenario, on the paper's model, the exact equations and the
# Bullet ground truth, written under renders/paper/:
#   validate/       Bullet checked against the exact equations
#   compare.md, report.md, figures/   the tables, the verdicts, Figs. 2-6
#   video-*/video.mp4                 side by side on Bullet; model vs engine
#   transient/frames/                 the first second at quarter speed, PNG
#   audit/audit.md                    which claims survive the paper's open choices
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
out=renders/paper
build/cartpole validate --out "$out/validate"
build/cartpole compare assets/scenarios/paper.toml --controllers aftsmc-do,afotvsmc \
  --plants paper,exact,bullet --out "$out" --video
build/cartpole render "$out/aftsmc-do-bullet" "$out/afotvsmc-bullet" --layout tiles \
  --frames --video --t0 0 --t1 1 --speed 0.25 --out "$out/transient"
build/cartpole audit assets/scenarios/paper.toml --out "$out/audit"
echo "open $out/report.md and $out/audit/audit.md"
