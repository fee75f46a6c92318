#pragma once
// Builds the truth plant a scenario names and resolves the truth parameters
// (URDF values, overridden by any truth.* key that is set).

#include <memory>

#include "cartpole/plant/plant.h"
#include "cartpole/scenario/scenario.h"

namespace cartpole {

// Fills every truth value that is NaN (the body, the viscous and Coulomb
// friction, the tip mass) and truth.pole_segments left at 1 from the URDF
// (truth.urdf, or the shipped assets/cartpole.urdf), then checks the
// cross-key bounds (stiction, the flexible pole's frequency against sim.dt).
void resolve_truth(Scenario& scenario);
// `scenario` must be resolved.
[[nodiscard]] std::unique_ptr<Plant> make_plant(const Scenario& scenario);

}  // namespace cartpole
