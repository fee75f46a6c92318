// Cost of the closed loop, per control step, against its floors:
//   rollout/<plant>     run_rollout (sensor, controller, actuator, disturbance,
//                       logging into the preallocated trajectory)
//   bare/<plant>        the same plant and controller in a hand-written loop:
//                       measure, update, step; nothing else (a constant
//                       disturbance, 0.5 on the pole)
//   bare_disturbed/<plant>  the bare loop with the scenario's own disturbance
//                       (eq. 33, its random term drawn per period, on the pole
//                       channel as in the default scenario): the physics the
//                       rollout must do, without its sensor, actuator,
//                       logging, lumped-Delta column and metrics
//   rk4_floor           PaperPlant::step alone (the analytic RK4 floor)
//   csv                 formatting the trajectory as CSV, per row
// Compare rollout/X with bare/X (and bare_disturbed/X) in the same run: the
// target is <= 1.2x.
//   bench_rollout --benchmark_repetitions=5 --benchmark_enable_random_interleaving=true
#include <memory>
#include <string>

#include <benchmark/benchmark.h>

#include "cartpole/app/builtin_registry.h"
#include "cartpole/app/run_scenario.h"
#include "cartpole/app/plants.h"
#include "cartpole/plant/analytic_plants.h"
#include "cartpole/sim/disturbance.h"
#include "cartpole/sim/reference.h"
#include "cartpole/sim/rollout.h"
#include "cartpole/sim/trajectory.h"

namespace cartpole {
namespace {

RunPlan plan_on(const std::string& plant) {
  Scenario s = default_scenario();
  s.select_plant(plant);
  s.sim.duration = 2.0;
  return compile(s, "defaults");
}

void BM_Rollout(benchmark::State& state, const std::string& kind) {
  const RunPlan plan = plan_on(kind);
  auto plant = make_plant(plan);
  auto controller = make_controller(plan);
  std::size_t steps = 0;
  for (auto _ : state) {
    RolloutResult r = run_rollout(plan, *plant, *controller);
    benchmark::DoNotOptimize(r.trajectory.rows());
    steps += r.trajectory.rows() - 1;
  }
  state.counters["ns_per_step"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// The hand-written loop; with `disturbed`, the scenario's disturbance on
// the pole channel, else a constant 0.5.
void bare_loop(benchmark::State& state, const std::string& kind, bool disturbed) {
  const RunPlan plan = plan_on(kind);
  const Scenario& s = plan.scenario;
  auto plant = make_plant(plan);
  auto controller = make_controller(plan);
  const auto periods = static_cast<std::size_t>(s.sim.duration / s.sim.control_period);
  const std::unique_ptr<Reference> reference = s.reference_entry().make(s.selected_reference_params());
  const std::unique_ptr<Disturbance> disturbance =
      s.disturbance_entry().make(s.selected_disturbance_params(), s.disturbance_seed);
  std::size_t steps = 0;
  for (auto _ : state) {
    plant->reset(s.initial);
    for (std::size_t k = 0; k < periods; ++k) {
      const double t = static_cast<double>(k) * s.sim.control_period;
      const CartPoleState x = plant->state();
      const Observation obs{t, x.x, x.x_dot, x.theta, x.theta_dot};
      const ReferenceSample ref = reference->evaluate(t);
      if (k == 0) controller->reset(obs, ref);
      const double u = controller->update(obs, ref, s.sim.control_period);
      double delta = 0.5;
      if (disturbed) {
        disturbance->begin_control_period();
        delta = disturbance->evaluate(x.theta, x.theta_dot, t);
      }
      plant->step({u, delta}, s.sim.dt);
    }
    benchmark::DoNotOptimize(plant->state().theta);
    steps += periods;
  }
  state.counters["ns_per_step"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_Bare(benchmark::State& state, const std::string& kind) { bare_loop(state, kind, false); }
void BM_BareDisturbed(benchmark::State& state, const std::string& kind) { bare_loop(state, kind, true); }

void BM_Rk4Floor(benchmark::State& state) {
  PaperPlant plant(CartPoleParams{});
  plant.reset({0, 0, 0.3, -0.2});
  for (auto _ : state) {
    plant.step({0.1, 0.0}, 1e-3);
    benchmark::DoNotOptimize(plant.state().theta);
  }
}

void BM_Csv(benchmark::State& state) {
  const RunPlan plan = plan_on("exact");
  auto plant = make_plant(plan);
  auto controller = make_controller(plan);
  const RolloutResult r = run_rollout(plan, *plant, *controller);
  std::string out;
  for (auto _ : state) {
    write_trajectory_csv(r.trajectory, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["ns_per_row"] = benchmark::Counter(static_cast<double>(r.trajectory.rows()),
                                                    benchmark::Counter::kIsIterationInvariantRate |
                                                        benchmark::Counter::kInvert);
  state.counters["bytes_per_row"] = static_cast<double>(out.size()) / static_cast<double>(r.trajectory.rows());
}

BENCHMARK_CAPTURE(BM_Rollout, paper, "paper")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Bare, paper, "paper")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BareDisturbed, paper, "paper")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Rollout, bullet, "bullet")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Bare, bullet, "bullet")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Rk4Floor);
BENCHMARK(BM_Csv)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace cartpole

BENCHMARK_MAIN();
