#pragma once
// The registry of the components this build ships: every controller, plant,
// reference and disturbance, listed once in builtin_registry.cpp.

#include <memory>

#include "cartpole/scenario/registry.h"
#include "cartpole/scenario/scenario.h"

namespace cartpole {

// Built on first use, then shared and immutable.
[[nodiscard]] std::shared_ptr<const Registry> builtin_registry();
// A copy of the built-in registry that a caller may extend (tests, embedders).
[[nodiscard]] Registry copy_builtin_registry();
// make_scenario(builtin_registry()): the defaults.
[[nodiscard]] Scenario default_scenario();
// load_scenario(path, builtin_registry()).
[[nodiscard]] Scenario load_builtin_scenario(const std::string& path);

}  // namespace cartpole
