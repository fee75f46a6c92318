#pragma once
// Bullet's integrators for the cart-pole multibody (scenario key
// bullet.integrator): classical RK4 (btMultiBody::useRK4Integration) or
// Bullet's default semi-implicit Euler (v += dt a(q, v); q += dt v).
// Bullet-free, like everything the registry needs to know of the plant
// before it is built (app/bullet_module.h loads the engine itself).

#include "cartpole/base/params.h"

namespace cartpole {

enum class BulletIntegrator { kRk4, kEuler };

// [plant.bullet]
struct BulletParams {
  BulletIntegrator integrator = BulletIntegrator::kRk4;
};
void describe_params(BulletParams& p, ParamVisitor& v);

}  // namespace cartpole
