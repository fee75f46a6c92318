#pragma once
// One rollout of a compiled plan (run_plan.h), end to end: plant and
// controller built, loop run, metrics computed, the run's record returned
// typed. Every command goes through here; the record becomes text only where
// a file is written (run_output.h).

#include <atomic>
#include <cstddef>
#include <functional>
#include <limits>
#include <memory>

#include "cartpole/app/provenance.h"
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

// The record of one run: everything its folder's files hold (summary.json
// is written from it by run_output.h's summary_json).
struct RunOutcome {
  Scenario scenario;          // as run, truth resolved (the plan's)
  std::string scenario_toml;  // its scenario.toml text (the plan's)
  RolloutResult result;       // status, stop time and reason, samples, constraints, impacts, ...
  Metrics metrics;
  // The controller that ran and its parameters ("controller", "gains"): the
  // scenario's selected one, or one from outside the registry (a Python
  // controller: its label and no parameters).
  std::string controller;
  ParamSet gains;
  Provenance provenance;
};

// Runs a plan; `stop` (may be null) interrupts the loop (status
// "interrupted"); with a `sink` the rows stream to it (the result's
// trajectory is then empty; result.samples counts them); a `controller` (not
// owned, e.g. one written in Python) runs in place of the plan's (the
// caller names it in the record); at period `interrupt_at_period` the run
// stops as interrupted (RolloutOptions). Throws InputError when the plant
// refuses a step (e.g. a step Bullet cannot take).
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
