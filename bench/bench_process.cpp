// Whole processes, start to exit (wall clock from posix_spawn to waitpid),
// each against its floors timed in the same run:
//   run_10s      cartpole run paper.toml --plant paper --out DIR: the paper's
//                10 s scenario on the paper plant, 10 001 rows of CSV,
//                every file fsync'ed and renamed into place (target < 15 ms)
//   help         cartpole --help: the same binary's start-up and exit alone
//   true         /bin/true: what starting any process costs on this machine
// Counters: ms (mean per process); run_10s also ratio_vs_target = ms / 15.
// scripts/bench.sh prints run_10s - help: the work beyond start-up.

#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "cartpole/render/subprocess.h"

namespace cartpole {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr double kTargetMs = 15.0;

double run_ms(const std::vector<std::string>& argv) {
  const Clock::time_point start = Clock::now();
  Subprocess child(argv, SpawnOptions{});
  const int code = child.wait();
  const double ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  if (code != 0) throw std::runtime_error(argv[0] + " exited with " + std::to_string(code));
  return ms;
}

// Times `argv` per iteration; returns the mean [ms].
double time_process(benchmark::State& state, const std::vector<std::string>& argv) {
  double total = 0.0;
  for (auto _ : state) {
    const double ms = run_ms(argv);
    state.SetIterationTime(ms / 1e3);
    total += ms;
  }
  const double mean = total / static_cast<double>(state.iterations());
  state.counters["ms"] = mean;
  return mean;
}

void BM_True(benchmark::State& state) { time_process(state, {"/bin/true"}); }

void BM_Help(benchmark::State& state) { time_process(state, {CARTPOLE_CLI_PATH, "--help"}); }

void BM_Run10s(benchmark::State& state) {
  const fs::path root = fs::temp_directory_path() / "cartpole_bench_process";
  fs::remove_all(root);
  fs::create_directories(root);
  const std::string scenario = std::string(CARTPOLE_SOURCE_DIR) + "/assets/scenarios/paper.toml";
  double total = 0.0;
  std::size_t k = 0;
  for (auto _ : state) {
    // A fresh folder each time: `run` never overwrites one.
    const std::string out = (root / ("run" + std::to_string(k++))).string();
    const double ms = run_ms({CARTPOLE_CLI_PATH, "run", scenario, "--plant", "paper", "--out", out});
    state.SetIterationTime(ms / 1e3);
    total += ms;
  }
  fs::remove_all(root);
  const double mean = total / static_cast<double>(state.iterations());
  state.counters["ms"] = mean;
  state.counters["ratio_vs_target"] = mean / kTargetMs;
}

BENCHMARK(BM_True)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Help)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Run10s)->UseManualTime()->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace cartpole

BENCHMARK_MAIN();
