// cartpole_bullet.so: the Bullet plant and validate's checks of it, as a
// module that app/bullet_module.cpp loads with dlopen the first time either
// is wanted. Linked into every program, Bullet's three libraries cost each
// process start ~5 ms on the 2-core machines this was measured on (an empty
// program linking them: 10 ms start to exit, 5 ms without), most of it page
// faults of their relocations.
#include "cartpole/plant/bullet_plant.h"
#include "validate_engine_truth.h"

#define CARTPOLE_EXPORT extern "C" __attribute__((visibility("default")))

// Throws what the BulletPlant constructor throws (std::invalid_argument for
// what it cannot simulate).
CARTPOLE_EXPORT cartpole::Plant* cartpole_bullet_make_plant(const cartpole::CartPoleParams* truth,
                                                           const cartpole::Friction* friction,
                                                           cartpole::BulletIntegrator integrator,
                                                           const cartpole::EngineTruth* engine) {
  return new cartpole::BulletPlant(*truth, *friction, integrator, *engine);
}

CARTPOLE_EXPORT void cartpole_bullet_validate(const cartpole::CartPoleParams* truth, double dt,
                                             double duration, cartpole::ValidationReport* report) {
  *report = cartpole::run_bullet_validation(*truth, dt, duration);
}
