// Cost of `predict` and `identify` on the 40 shipped SensorsINI recordings
// (assets/scenarios/rig-sensorsini.toml, sim.dt = 4 ms), on 2 worker threads:
//   predict/<model>      k-step prediction at 0.1, 0.2, 0.5 s from every row
//   steps/<model>        the same plant steps alone, in one thread, without
//                        the predictor (reset, actuator, window bookkeeping):
//                        the floor, and the baseline of the ratios below
//   identify_bullet      the whole fit of identify's default keys on Bullet
//                        (stride 5, horizons to 0.5 s), as `cartpole identify
//                        assets/recordings/*.csv --scenario <rig> --plant bullet`
// After the runs, predict/steps per model and identify/steps (its steps:
// its predictions times a fifth of predict's) are printed: close to 1/2 (two
// threads) means the plant's steps dominate. Run from anywhere:
//   bench_rig --benchmark_min_time=1
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "cartpole/analysis/identification.h"
#include "cartpole/analysis/prediction_study.h"
#include "cartpole/app/builtin_registry.h"
#include "cartpole/app/plants.h"
#include "cartpole/app/run_plan.h"

namespace cartpole {
namespace {

const std::vector<double> kHorizons{0.1, 0.2, 0.5};
constexpr std::size_t kIdentifyStride = 5;  // identify's default --stride

RunPlan rig() {
  const std::filesystem::path root(CARTPOLE_SOURCE_DIR);
  std::filesystem::current_path(root);  // the scenario names the URDF relative to the root
  return compile(load_builtin_scenario("assets/scenarios/rig-sensorsini.toml"), "rig-sensorsini.toml");
}

const std::vector<Recording>& recordings() {
  static const std::vector<Recording> recs = [] {
    std::vector<std::string> paths;
    for (int i = 0; i < 40; ++i) paths.push_back("assets/recordings/Experiment-" + std::to_string(i) + ".csv");
    return analysis::read_recordings(rig().scenario, paths);
  }();
  return recs;
}

std::map<std::string, double>& seconds() {
  static std::map<std::string, double> s;
  return s;
}

double& identify_predictions() {
  static double n = 0.0;
  return n;
}

void BM_Predict(benchmark::State& state, const std::string& model) {
  const analysis::PredictionSpec spec{rig(), {model}, kHorizons, 1, 2};
  analysis::ProgressLine quiet("bench", 1, false);
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(analysis::run_prediction_study(spec, recordings(), quiet));
    seconds()["predict/" + model] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
}

// The plant steps predict takes, alone: every window's longest horizon at sim.dt.
void BM_Steps(benchmark::State& state, const std::string& model) {
  const RunPlan plan = analysis::model_plan(rig(), model);
  const Scenario& s = plan.scenario;
  std::size_t steps = 0;
  for (const Recording& r : recordings()) {
    const PredictionWindows w = make_windows(r, kHorizons, 1);
    for (std::size_t i = 0; i < w.count(); ++i) {
      std::size_t last = w.start[i];
      for (std::size_t h = 0; h < w.horizons; ++h) {
        if (w.end[i * w.horizons + h] != kNoRow) last = std::max(last, w.end[i * w.horizons + h]);
      }
      steps += static_cast<std::size_t>((r.t[last] - r.t[w.start[i]]) / s.sim.dt + 0.5);
    }
  }
  const std::unique_ptr<Plant> plant = make_plant(plan);
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    plant->reset(CartPoleState{0.0, 0.0, 2.8, 0.0});
    for (std::size_t k = 0; k < steps; ++k) {
      if (k % 125 == 0) plant->reset(CartPoleState{0.0, 0.0, 2.8, 0.0});
      plant->step(PlantInput{1.0, 0.0}, s.sim.dt);
    }
    benchmark::DoNotOptimize(plant->state());
    seconds()["steps/" + model] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  state.counters["steps"] = static_cast<double>(steps);
}

// The whole fit `cartpole identify` makes with the rig's default keys on
// Bullet, all 40 recordings, stride 5, 2 threads (the speed target: < 3 min).
void BM_IdentifyBullet(benchmark::State& state) {
  const analysis::IdentifySpec spec{
      analysis::model_plan(rig(), "bullet"),
      {"actuator.gain", "truth.cart_viscous", "truth.pivot_viscous", "actuator.lag", "truth.pole_length"},
      kHorizons, kIdentifyStride, 2, 50, false};
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const analysis::IdentifyResult r = analysis::identify(spec, recordings());
    seconds()["identify/bullet"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    state.counters["iterations"] = static_cast<double>(r.iterations.size() - 1);
    // The fit's predictions, plus the covariance's final Jacobian (1 + 2p).
    state.counters["predictions"] = static_cast<double>(r.predictions + 1 + 2 * spec.keys.size());
    identify_predictions() = state.counters["predictions"];
  }
}

BENCHMARK_CAPTURE(BM_Predict, exact, "exact")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK_CAPTURE(BM_Steps, exact, "exact")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK_CAPTURE(BM_Predict, bullet, "bullet")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK_CAPTURE(BM_Steps, bullet, "bullet")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_IdentifyBullet)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

}  // namespace
}  // namespace cartpole

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  for (const char* m : {"exact", "bullet"}) {
    const auto& s = cartpole::seconds();
    const auto p = s.find(std::string("predict/") + m);
    const auto f = s.find(std::string("steps/") + m);
    if (p != s.end() && f != s.end()) {
      std::printf("predict/%s over its plant steps alone: %.2f (2 threads; 0.5 = the steps are all)\n", m,
                  p->second / f->second);
    }
  }
  // identify predicts every kIdentifyStride-th window: per prediction, 1/kIdentifyStride of predict's steps.
  const auto& s = cartpole::seconds();
  const auto i = s.find("identify/bullet");
  const auto f = s.find("steps/bullet");
  if (i != s.end() && f != s.end()) {
    const double n = cartpole::identify_predictions();
    const double steps_alone = n * f->second / cartpole::kIdentifyStride;
    std::printf("identify/bullet over its plant steps alone: %.2f (%.0f predictions; 2 threads; 0.5 = the steps are all)\n",
                i->second / steps_alone, n);
  }
  benchmark::Shutdown();
  return 0;
}
