#pragma once
// What a scenario changes from the defaults, derived from the schema: every
// key of describe_keys(scenario) whose value differs from the same key of
// describe_keys(defaults). Reports print this as their set-up, so every
// table (sim, initial, nominal, truth, actuator, sensor, track, metrics, the
// selected reference, disturbance and plant) is covered without a key list.

#include <string>
#include <vector>

#include "cartpole/scenario/scenario.h"

namespace cartpole::analysis {

struct KeyDifference {
  std::string key;            // full dotted key, e.g. "actuator.u_max"
  std::string value;          // TOML text in the scenario
  std::string default_value;  // TOML text in the defaults
  std::string unit;
};

struct DiffOptions {
  // Leave out controller.name, sim.plant and every [controller.<name>]
  // table (reports list the controllers and their gains on their own).
  bool skip_selection = true;
};

// Keys of `scenario` that differ from `defaults`, in schema order. The
// parameter tables of components the scenario does not select
// ([reference.<other>], [plant.<other>], ...) are left out: they do not act.
[[nodiscard]] std::vector<KeyDifference> scenario_difference(const Scenario& scenario, const Scenario& defaults,
                                                             const DiffOptions& options = {});

// The keys where two scenarios differ (both ways, schema order): what tells
// saved runs apart in a legend. Component tables are compared only for the
// components either scenario selects.
[[nodiscard]] std::vector<KeyDifference> scenario_difference_between(const Scenario& a, const Scenario& b);

}  // namespace cartpole::analysis
