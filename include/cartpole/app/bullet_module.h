#pragma once
// The Bullet plant, from the module build/cartpole_bullet.so
// (src/engine/), loaded with dlopen the first time a Bullet plant or
// validate_bullet (app/validate.h) is wanted: a program that never
// simulates on Bullet never loads Bullet, which cost every process start
// ~5 ms. The module's path is fixed at build time (the build tree);
// CARTPOLE_BULLET_MODULE in the environment names another one.

#include <memory>

#include "cartpole/model/cartpole_params.h"
#include "cartpole/model/exact_model.h"
#include "cartpole/plant/bullet_integrator.h"
#include "cartpole/plant/plant.h"
#include "cartpole/plant/plant_entry.h"
#include "cartpole/plant/truth.h"

namespace cartpole {

// A BulletPlant (plant/bullet_plant.h) as a Plant. Throws what its
// constructor throws, and std::runtime_error naming the module if it
// cannot be loaded.
[[nodiscard]] std::unique_ptr<Plant> make_bullet_plant(const CartPoleParams& truth, const Friction& friction,
                                                       BulletIntegrator integrator, const EngineTruth& engine = {});

// Registry entry "bullet": the ground truth.
[[nodiscard]] PlantEntry bullet_plant_entry();

}  // namespace cartpole
