#!/usr/bin/env bash
# Set-up, build, and the paper's comparison: AFTSMC-DO against AFOTVSMC on
# Section IV's scenario, written under renders/paper/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
out=renders/paper
for controller in aftsmc-do afotvsmc; do
  build/cartpole run assets/scenarios/paper.toml --controller "$controller" --out "$out/$controller-paper"
done
