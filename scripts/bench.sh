#!/usr/bin/env bash
# Builds (Release), runs the benchmarks and prints every performance target
# (issue 13) with its floor timed in the same run and the ratio.
#   bash scripts/bench.sh                  # render rollout bullet process
#   bash scripts/bench.sh rollout process  # some of them
#   bash scripts/bench.sh all paper        # all of them, then times scripts/paper.sh
# Extra Google Benchmark flags go in BENCH_ARGS, e.g.
#   BENCH_ARGS=--benchmark_repetitions=3 bash scripts/bench.sh
# Output: build/bench/<name>.txt (console), <name>.json, summary.md.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir="${CARTPOLE_BUILD_DIR:-build}"
bash scripts/build.sh >/dev/null

benches=()
paper=0
for arg in "$@"; do
  case "$arg" in
    all) benches+=(render rollout bullet process) ;;
    paper) paper=1 ;;
    *) benches+=("$arg") ;;
  esac
done
[ "${#benches[@]}" -gt 0 ] || [ "$paper" -eq 1 ] || benches=(render rollout bullet process)
out_dir="$build_dir/bench"
rm -rf "$out_dir"
mkdir -p "$out_dir"

echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ //'); load $(cut -d' ' -f1-3 /proc/loadavg); $(date -u)"
for name in "${benches[@]}"; do
  binary="$build_dir/bench_$name"
  [ -x "$binary" ] || { echo "no benchmark $binary" >&2; exit 1; }
  # The loop's benchmarks allocate and free a trajectory per rollout: run in
  # a fixed order, what an earlier benchmark left in the heap would colour
  # the later ones, so they are repeated in random order (bench/summary.py
  # keeps the fastest repetition of each).
  own_args=()
  [ "$name" = rollout ] && own_args=(--benchmark_repetitions=9 --benchmark_enable_random_interleaving=true)
  # shellcheck disable=SC2086  # BENCH_ARGS is a list of flags
  "$binary" --benchmark_out="$out_dir/$name.json" --benchmark_out_format=json "${own_args[@]}" ${BENCH_ARGS:-} \
    | tee "$out_dir/$name.txt"
done

paper_seconds=()
if [ "$paper" -eq 1 ]; then
  start_ns=$(date +%s%N)
  bash scripts/paper.sh >"$out_dir/paper.txt" 2>&1
  elapsed_ms=$((($(date +%s%N) - start_ns) / 1000000))
  paper_seconds=("$((elapsed_ms / 1000)).$(printf '%03d' $((elapsed_ms % 1000)))")
fi

echo
python3 bench/summary.py "$out_dir" "${paper_seconds[@]}" | tee "$out_dir/summary.md"
