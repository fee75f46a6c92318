// Whole processes, start to exit (wall clock from posix_spawn to waitpid),
// each against its floors timed in the same run:
//   run_10s      cartpole run paper.toml --plant paper --out DIR: the paper's
//                10 s scenario on the paper plant, 10 001 rows of CSV,
//                every file fsync'ed and renamed into place (target < 15 ms)
//   help         cartpole --help: the same binary's start-up and exit alone
//   true         /bin/true: what starting any process costs on this machine
// Counters: ms (mean per process); run_10s also ratio_vs_target = ms / 15.
// scripts/bench.sh prints run_10s beside both floors.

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

// Start to exit of `argv` [ms]; throws std::runtime_error naming the
// command if it cannot start or exits non-zero.
double run_ms(const std::vector<std::string>& argv) {
  const Clock::time_point start = Clock::now();
  Subprocess child(argv, SpawnOptions{});
  const int code = child.wait();
  const double ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  if (code != 0) {
    std::string command;
    for (const std::string& a : argv) command += (command.empty() ? "" : " ") + a;
    throw std::runtime_error(command + " exited with " + std::to_string(code));
  }
  return ms;
}

// Times `argv(k)` for iterations k = 0, 1, ...; sets the mean [ms] as the
// counter "ms" and returns it. A failing command ends the benchmark with its
// message (the others still run), not the program.
template <class Argv>
double time_process(benchmark::State& state, Argv argv) {
  double total = 0.0;
  std::size_t k = 0;
  for (auto _ : state) {
    try {
      const double ms = run_ms(argv(k++));
      state.SetIterationTime(ms / 1e3);
      total += ms;
    } catch (const std::exception& e) {
      state.SkipWithError(e.what());
      return 0.0;
    }
  }
  const double mean = total / static_cast<double>(state.iterations());
  state.counters["ms"] = mean;
  return mean;
}

void BM_True(benchmark::State& state) {
  time_process(state, [](std::size_t) { return std::vector<std::string>{"/bin/true"}; });
}

void BM_Help(benchmark::State& state) {
  time_process(state, [](std::size_t) { return std::vector<std::string>{CARTPOLE_CLI_PATH, "--help"}; });
}

void BM_Run10s(benchmark::State& state) {
  const fs::path root = fs::temp_directory_path() / "cartpole_bench_process";
  std::error_code error;
  fs::remove_all(root, error);
  if (!fs::create_directories(root, error)) {
    state.SkipWithError(("cannot make " + root.string() + ": " + error.message()).c_str());
    return;
  }
  const std::string scenario = std::string(CARTPOLE_SOURCE_DIR) + "/assets/scenarios/paper.toml";
  // A fresh folder each time: `run` never overwrites one.
  const double mean = time_process(state, [&](std::size_t k) {
    return std::vector<std::string>{CARTPOLE_CLI_PATH, "run",  scenario, "--plant", "paper",
                                    "--out",           (root / ("run" + std::to_string(k))).string()};
  });
  fs::remove_all(root, error);
  if (mean > 0.0) state.counters["ratio_vs_target"] = mean / kTargetMs;
}

BENCHMARK(BM_True)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Help)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Run10s)->UseManualTime()->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace cartpole

BENCHMARK_MAIN();
