#pragma once
// One rollout of a compiled plan (run_plan.h), end to end: plant and
// controller built, loop run, metrics and summary computed. Every command
// goes through here.

#include <atomic>
#include <cstddef>
#include <functional>
#include <limits>
#include <memory>

#include <nlohmann/json.hpp>

#include "cartpole/app/run_plan.h"
#include "cartpole/scenario/scenario.h"
#include "cartpole/sim/metrics.h"
#include "cartpole/sim/rollout.h"

namespace cartpole {

// The plan's controller, built with its nominal model.
[[nodiscard]] std::unique_ptr<Controller> make_controller(const RunPlan& plan);
// The loop with the plan's reference and disturbance on a given plant and
// controller (neither owned).
[[nodiscard]] RolloutResult run_rollout(const RunPlan& plan, Plant& plant, Controller& controller,
                                        const RolloutOptions& options = {});

struct RunOutcome {
  Scenario scenario;          // as run, truth resolved (the plan's)
  std::string scenario_toml;  // its scenario.toml text (the plan's)
  RolloutResult result;
  Metrics metrics;
  nlohmann::ordered_json summary;
};

// Runs a plan; `stop` (may be null) interrupts the loop (status
// "interrupted"); with a `sink` the rows stream to it (the result's
// trajectory is then empty; result.samples counts them); a `controller` (not
// owned, e.g. one written in Python) runs in place of the plan's. summary
// carries "provenance" (provenance.h); at period `interrupt_at_period` the
// run stops as interrupted (RolloutOptions). Throws InputError when the
// plant refuses a step (e.g. a step Bullet cannot take).
[[nodiscard]] RunOutcome run_plan(const RunPlan& plan, const std::atomic<bool>* stop = nullptr,
                                  TrajectorySink* sink = nullptr, Controller* controller = nullptr,
                                  std::size_t interrupt_at_period = std::numeric_limits<std::size_t>::max());
// run_plan(compile(scenario, "scenario"), ...): one scenario run once, for
// tests and embedding programs (the commands compile their plans themselves).
[[nodiscard]] RunOutcome run_scenario(const Scenario& scenario, const std::atomic<bool>* stop = nullptr,
                                      TrajectorySink* sink = nullptr, Controller* controller = nullptr);
// Calls `run` with a sink that streams its rows into the CSV file `path`
// (formatted and written on a thread of their own: sim/background_sink.h)
// and publishes the file once `run` has returned.
[[nodiscard]] RunOutcome run_into_csv(const std::string& path,
                                      const std::function<RunOutcome(TrajectorySink*)>& run);
// run_plan with the rows streaming into `dir`/trajectory.csv, then the
// folder's other files (run_output.h's write_run_metadata). `dir` exists: a
// staging folder the caller publishes (base/staged_dir.h).
[[nodiscard]] RunOutcome run_plan_into(const RunPlan& plan, const std::string& dir,
                                       const std::atomic<bool>* stop = nullptr);

}  // namespace cartpole
