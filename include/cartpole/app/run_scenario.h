#pragma once
// One rollout of a scenario, end to end: truth resolved, plant and
// controller built, loop run, metrics and summary computed. The run, compare
// and sweep commands all go through here.

#include <nlohmann/json.hpp>

#include "cartpole/scenario/scenario.h"
#include "cartpole/sim/metrics.h"
#include "cartpole/sim/rollout.h"

namespace cartpole {

struct RunOutcome {
  Scenario scenario;  // as run, truth resolved
  RolloutResult result;
  Metrics metrics;
  nlohmann::ordered_json summary;
};

// Validates, resolves the truth from the URDF and runs. Throws InputError.
[[nodiscard]] RunOutcome run_scenario(Scenario scenario);

}  // namespace cartpole
