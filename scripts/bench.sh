#!/usr/bin/env bash
# Builds (Release) and runs the benchmarks, then prints each export's frame
# rate against its ffmpeg floor, timed in the same run.
#   bash scripts/bench.sh                 # bench_render
#   bash scripts/bench.sh render rollout  # bench_render, then bench_rollout
# Extra Google Benchmark flags go in BENCH_ARGS, e.g.
#   BENCH_ARGS=--benchmark_repetitions=3 bash scripts/bench.sh
# Output: build/bench/<name>.txt (console) and <name>.json.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir="${CARTPOLE_BUILD_DIR:-build}"
bash scripts/build.sh >/dev/null

benches=("$@")
[ "${#benches[@]}" -gt 0 ] || benches=(render)
out_dir="$build_dir/bench"
mkdir -p "$out_dir"

echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ //'); $(date)"
for name in "${benches[@]}"; do
  binary="$build_dir/bench_$name"
  [ -x "$binary" ] || { echo "no benchmark $binary" >&2; exit 1; }
  # shellcheck disable=SC2086  # BENCH_ARGS is a list of flags
  "$binary" --benchmark_out="$out_dir/$name.json" --benchmark_out_format=json ${BENCH_ARGS:-} \
    | tee "$out_dir/$name.txt"
done

# One line per benchmark with a frame rate: fps, and the floor and ratio when it has one.
echo
printf '%-44s %10s %10s %8s\n' benchmark fps floor_fps ratio
awk '/fps=/ {
  fps = floor = ratio = "-"
  for (i = 2; i <= NF; ++i) {
    split($i, kv, "=")
    sub(/\/s$/, "", kv[2])
    if (kv[1] == "fps") fps = kv[2]
    if (kv[1] == "floor_fps") floor = kv[2]
    if (kv[1] == "ratio_vs_ffmpeg") ratio = kv[2]
  }
  printf "%-44s %10s %10s %8s\n", $1, fps, floor, ratio
}' $(printf "$out_dir/%s.txt " "${benches[@]}")
