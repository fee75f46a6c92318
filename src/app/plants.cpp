#include "cartpole/app/plants.h"

#include <cmath>

#include "cartpole/plant/analytic_plants.h"
#include "cartpole/sim/errors.h"

namespace cartpole {

void resolve_truth(Scenario& scenario) {
  const CartPoleParams urdf;  // TODO(bullet): read assets/cartpole.urdf
  CartPoleParams& p = scenario.truth.params;
  if (std::isnan(p.cart_mass)) p.cart_mass = urdf.cart_mass;
  if (std::isnan(p.pole_mass)) p.pole_mass = urdf.pole_mass;
  if (std::isnan(p.pole_length)) p.pole_length = urdf.pole_length;
}

std::unique_ptr<Plant> make_plant(const Scenario& s) {
  switch (s.sim.plant) {
    case PlantKind::kPaper: return std::make_unique<PaperPlant>(s.truth.params);
    case PlantKind::kExact: return std::make_unique<ExactPlant>(s.truth.params, s.truth.friction);
    case PlantKind::kDoubleIntegrator: return std::make_unique<DoubleIntegratorPlant>();
    case PlantKind::kBullet: break;
  }
  throw InputError("sim.plant = \"bullet\": this build has no Bullet plant");
}

}  // namespace cartpole
