#pragma once
// The files of one run folder:
//   trajectory.csv  one row per control period (trajectory.h)
//   summary.json    status, diverged_at, reason, controller, gains, plant, seed, metrics...
//   scenario.toml   the resolved scenario, every key, to repeat the run
//   .cartpole-output  the folder's kind, "run" (base/output_folder.h)
// Each is written to a temporary name and renamed, so a reader never sees a
// half-written file.

#include <string>

#include <nlohmann/json.hpp>

#include "cartpole/app/run_scenario.h"
#include "cartpole/scenario/scenario.h"
#include "cartpole/sim/metrics.h"
#include "cartpole/sim/rollout.h"

namespace cartpole {

// A component's parameters as a JSON object, key -> value.
[[nodiscard]] nlohmann::ordered_json gains_json(const ParamSet& params);
// The summary.json document of a finished rollout.
[[nodiscard]] nlohmann::ordered_json make_summary(const Scenario& scenario,
                                                  const RolloutResult& result,
                                                  const Metrics& metrics);
// Throws InputError unless `dir` is absent or a directory: checked before a
// run so that a bad --out costs nothing.
void check_output_dir(const std::string& dir, const std::string& option);
// Writes the three files (and the .cartpole-output marker) of a run held in
// memory into a staging folder and publishes it as `dir` (base/staged_dir.h):
// `dir` never holds a mix of two runs. Throws InputError (environment) or
// std::runtime_error.
void write_run(const std::string& dir, const RunOutcome& run);
// The same files written straight into an existing folder `dir` (a staging
// folder the caller publishes).
void write_run_files(const std::string& dir, const RunOutcome& run);
// The run folder's files besides trajectory.csv (the marker, scenario.toml,
// summary.json), for a run whose rows streamed into the folder.
void write_run_metadata(const std::string& dir, const RunOutcome& run);

}  // namespace cartpole
