#include "cartpole/app/plants.h"

#include <cmath>
#include <mutex>

#include "cartpole/model/urdf_truth.h"
#include "cartpole/plant/analytic_plants.h"
#include "cartpole/plant/bullet_plant.h"

namespace cartpole {

namespace {

// load_cartpole_urdf swaps urdfdom's process-wide log handler while it
// parses; parallel sweeps resolve truths concurrently, so parses take turns.
CartPoleParams load_urdf_serialized(const std::string& path) {
  static std::mutex urdf_parse;
  const std::lock_guard<std::mutex> lock(urdf_parse);
  return load_cartpole_urdf(path);
}

}  // namespace

void resolve_truth(Scenario& scenario) {
  CartPoleParams& p = scenario.truth.params;
  if (!std::isnan(p.cart_mass) && !std::isnan(p.pole_mass) && !std::isnan(p.pole_length)) return;
  if (scenario.truth.urdf.empty()) scenario.truth.urdf = CARTPOLE_ASSET_DIR "/cartpole.urdf";
  const CartPoleParams urdf = load_urdf_serialized(scenario.truth.urdf);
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
  return std::make_unique<BulletPlant>(s.truth.params, s.truth.friction, s.bullet.integrator);
}

}  // namespace cartpole
