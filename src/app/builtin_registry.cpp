#include "cartpole/app/builtin_registry.h"

#include "cartpole/app/bullet_module.h"
#include "cartpole/control/afotvsmc.h"
#include "cartpole/control/aftsmc_do.h"
#include "cartpole/control/lqr.h"
#include "cartpole/control/pid.h"
#include "cartpole/control/simple_controllers.h"
#include "cartpole/control/smc.h"
#include "cartpole/control/super_twisting.h"
#include "cartpole/plant/analytic_plants.h"
#include "cartpole/sim/disturbance.h"
#include "cartpole/sim/reference.h"
#include "cartpole/sim/replay_controller.h"

namespace cartpole {

namespace {

// The registration list: one line per component. The first of each kind is
// the default a scenario selects.
Registry make_builtin_registry() {
  Registry r;
  r.controllers.add(aftsmc_do_entry());
  r.controllers.add(afotvsmc_entry());
  r.controllers.add(passive_entry());
  r.controllers.add(open_loop_entry());
  r.controllers.add(lqr_entry());
  r.controllers.add(pid_entry());
  r.controllers.add(smc_entry());
  r.controllers.add(super_twisting_entry());
  r.controllers.add(replay_entry());

  // The first plant is the default (sim.plant): the engine is the truth.
  r.plants.add(bullet_plant_entry());
  r.plants.add(paper_plant_entry());
  r.plants.add(exact_plant_entry());
  r.plants.add(double_integrator_plant_entry());

  r.references.add(paper_reference_entry());
  r.references.add(constant_reference_entry());
  r.references.add(step_reference_entry());
  r.references.add(sine_reference_entry());

  r.disturbances.add(paper_disturbance_entry());
  r.disturbances.add(zero_disturbance_entry());
  r.disturbances.add(constant_disturbance_entry());
  r.disturbances.add(sine_disturbance_entry());
  return r;
}

}  // namespace

std::shared_ptr<const Registry> builtin_registry() {
  static const std::shared_ptr<const Registry> registry =
      std::make_shared<const Registry>(make_builtin_registry());
  return registry;
}

Registry copy_builtin_registry() { return *builtin_registry(); }

Scenario default_scenario() { return make_scenario(builtin_registry()); }

Scenario load_builtin_scenario(const std::string& path) { return load_scenario(path, builtin_registry()); }

}  // namespace cartpole
