#pragma once
// The truth of a scenario resolved from its URDF (truth values left NaN,
// overridden by any truth.* key that is set), and the plant a compiled run
// plan names. Only compile() (run_plan.h) resolves a truth.

#include <memory>

#include "cartpole/app/run_plan.h"
#include "cartpole/plant/plant.h"
#include "cartpole/scenario/scenario.h"

namespace cartpole {

// Fills every truth value that is NaN (the body, the viscous and Coulomb
// friction, the tip mass) and truth.pole_segments left at 1 from the URDF
// (truth.urdf, or the shipped assets/cartpole.urdf), then checks the
// cross-key bounds (stiction, the flexible pole's frequency against sim.dt).
// `resolved`: a truth already resolved from the URDF the scenario names (a
// compiled base plan's), so the file is not read again; null: read it
// whenever the scenario leaves a value to it or names a file.
void resolve_truth(Scenario& scenario, const TruthSpec* resolved);
// The plan's plant, built with its truth (end stops included).
[[nodiscard]] std::unique_ptr<Plant> make_plant(const RunPlan& plan);

}  // namespace cartpole
