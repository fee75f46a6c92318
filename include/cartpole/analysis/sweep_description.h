#pragma once
// What a sweep runs, typed: the "sweep" object of sweep.json and of
// sweep.pending.json (sweep.h describe_sweep makes it from a plan). Two
// folders belong to one sweep when their descriptions are equal: merge and
// --resume compare them.

#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "cartpole/analysis/sweep_spec.h"

namespace cartpole::analysis {

struct SweepDescription {
  std::string scenario;                  // the scenario file as given
  std::vector<std::string> overrides;    // --set KEY=VALUE, in order
  std::string plant;                     // registered name
  std::vector<std::string> controllers;  // in sweep order
  std::vector<std::string> parameters;   // spec.keys(): the parameter columns
  std::vector<std::string> metrics;      // the metric columns
  SweepSpec spec;
  std::size_t points_per_controller = 0;
  std::size_t rollouts = 0;
  std::string base_scenario;  // the resolved base scenario as TOML

  bool operator==(const SweepDescription&) const = default;
};

// The JSON object, keys in the order of the fields above.
[[nodiscard]] nlohmann::ordered_json to_json(const SweepDescription& sweep);
// Inverse of to_json. Throws nlohmann::json::exception on a missing key or
// a wrong type, InputError naming `origin` on a malformed spec.
[[nodiscard]] SweepDescription sweep_description_from_json(const nlohmann::ordered_json& j, const std::string& origin);

}  // namespace cartpole::analysis
