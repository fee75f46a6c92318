#pragma once
// Writing a run folder (base/run_folder.h lists its files): each file is
// written to a temporary name and renamed, so a reader never sees a
// half-written file; with the .cartpole-output marker, kind "run"
// (base/output_folder.h).

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "cartpole/app/run_scenario.h"
#include "cartpole/base/run_folder.h"
#include "cartpole/scenario/scenario.h"
#include "cartpole/sim/metrics.h"
#include "cartpole/sim/rollout.h"

namespace cartpole {

// One parameter of a component as summary.json "gains" records it: a real
// (nan and inf as their TOML text), an integer, a boolean or text (a choice's name).
struct GainValue {
  std::string key;
  std::variant<double, std::uint64_t, bool, std::string> value;
};
[[nodiscard]] std::vector<GainValue> gain_values(const ParamSet& params);
// A component's parameters as a JSON object, key -> value.
[[nodiscard]] nlohmann::ordered_json gains_json(const ParamSet& params);
// The summary.json document of a run, and its "metrics" object (which
// compare.json repeats).
[[nodiscard]] nlohmann::ordered_json summary_json(const RunOutcome& run);
[[nodiscard]] nlohmann::ordered_json metrics_json(const RunOutcome& run);
// Throws InputError unless `dir` is absent or a directory: checked before a
// run so that a bad --out costs nothing.
void check_output_dir(const std::string& dir, const std::string& option);
// The text of one of the folder's files for a run held in memory (a
// streamed run's trajectory.csv is already on disk: its result has no rows).
[[nodiscard]] std::string run_file_text(RunFile file, const RunOutcome& run);
// Writes every file (and the .cartpole-output marker) of a run held in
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
