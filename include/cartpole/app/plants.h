#pragma once
// Builds the truth plant a scenario names and resolves the truth parameters
// (URDF values, overridden by any truth.* key that is set).

#include <memory>

#include "cartpole/plant/plant.h"
#include "cartpole/scenario/scenario.h"

namespace cartpole {

// Fills truth.cart_mass, truth.pole_mass and truth.pole_length that are NaN
// from the URDF (truth.urdf, or the shipped assets/cartpole.urdf).
void resolve_truth(Scenario& scenario);
// `scenario` must be resolved.
[[nodiscard]] std::unique_ptr<Plant> make_plant(const Scenario& scenario);

}  // namespace cartpole
