#pragma once
// One rollout of a scenario, end to end: truth resolved, plant and
// controller built, loop run, metrics and summary computed. The run, compare
// and sweep commands all go through here.

#include <atomic>
#include <functional>
#include <memory>

#include <nlohmann/json.hpp>

#include "cartpole/scenario/scenario.h"
#include "cartpole/sim/metrics.h"
#include "cartpole/sim/rollout.h"

namespace cartpole {

// The loop's configuration from a scenario.
[[nodiscard]] RolloutConfig rollout_config(const Scenario& scenario);
// The selected controller, built with the scenario's nominal model.
[[nodiscard]] std::unique_ptr<Controller> make_controller(const Scenario& scenario);
// The loop with the scenario's reference and disturbance on a given plant
// and controller (neither owned).
[[nodiscard]] RolloutResult run_rollout(const Scenario& scenario, Plant& plant, Controller& controller,
                                        const RolloutOptions& options = {});

struct RunOutcome {
  Scenario scenario;  // as run, truth resolved
  RolloutResult result;
  Metrics metrics;
  nlohmann::ordered_json summary;
};

// What run_scenario checks and resolves before it builds anything:
// validate_scenario (its messages start with `origin`), then the truth
// resolved from the URDF with its rules between keys (plants.h
// resolve_truth). Throws InputError.
void prepare_scenario(Scenario& scenario, const std::string& origin);
// Validates, resolves the truth from the URDF (prepare_scenario) and runs; `stop` (may be null)
// interrupts the loop (status "interrupted"); with a `sink` the rows stream
// to it (the result's trajectory is then empty; result.samples counts them);
// a `controller` (not owned, e.g. one written in Python) runs in place of the
// scenario's selected one. summary carries "provenance"
// (provenance.h). Throws InputError, also when the plant refuses a step
// (e.g. a step Bullet cannot take).
[[nodiscard]] RunOutcome run_scenario(Scenario scenario, const std::atomic<bool>* stop = nullptr,
                                      TrajectorySink* sink = nullptr, Controller* controller = nullptr);
// Calls `run` with a sink that streams its rows into the CSV file `path`
// (formatted and written on a thread of their own: sim/background_sink.h)
// and publishes the file once `run` has returned.
[[nodiscard]] RunOutcome run_into_csv(const std::string& path,
                                      const std::function<RunOutcome(TrajectorySink*)>& run);
// run_scenario with the rows streaming into `dir`/trajectory.csv, then the
// folder's other files (run_output.h's write_run_metadata). `dir` exists: a
// staging folder the caller publishes (base/staged_dir.h).
[[nodiscard]] RunOutcome run_scenario_into(const Scenario& scenario, const std::string& dir,
                                           const std::atomic<bool>* stop = nullptr);

}  // namespace cartpole
