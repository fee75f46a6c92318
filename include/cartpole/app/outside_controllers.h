#pragma once
// Controllers defined outside the registry, such as objects written in
// Python: a scenario extended with their entries, so that compile, run_plan,
// compare and sweeps run them exactly as registered ones; and the run folders
// they leave (scenario.toml names the controller "python:<Class>"), which
// analysis reads back and replay refuses with one line saying why.

#include <string>
#include <string_view>
#include <vector>

#include "cartpole/control/controller_entry.h"
#include "cartpole/scenario/scenario.h"

namespace cartpole {

// The names of controllers written in Python begin with it: "python:<Class>".
inline constexpr std::string_view kPythonControllerPrefix = "python:";

// `scenario` on a copy of its registry with `entries` added after the
// registered controllers (their parameters at the entries' defaults); the
// selection is unchanged. Throws std::logic_error for a name already taken.
[[nodiscard]] Scenario with_controllers(const Scenario& scenario, std::vector<ControllerEntry> entries);

// A run folder's scenario.toml parsed against the built-in registry. A
// controller.name beginning "python:" gets a stand-in entry whose factory
// throws InputError: a run folder cannot re-create a Python object. Throws
// InputError as parse_scenario does.
[[nodiscard]] Scenario parse_run_scenario(std::string_view text, const std::string& origin);

}  // namespace cartpole
