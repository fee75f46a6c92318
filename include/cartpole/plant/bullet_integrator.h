#pragma once
// Bullet's integrators for the cart-pole multibody (scenario key
// bullet.integrator): classical RK4 (btMultiBody::useRK4Integration) or
// Bullet's default semi-implicit Euler (v += dt a(q, v); q += dt v).

namespace cartpole {

enum class BulletIntegrator { kRk4, kEuler };

}  // namespace cartpole
