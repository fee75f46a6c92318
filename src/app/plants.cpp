#include "cartpole/app/plants.h"

#include <cmath>
#include <mutex>

#include "cartpole/base/errors.h"
#include "cartpole/base/number_format.h"
#include "cartpole/model/urdf_truth.h"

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
  const EngineTruth& e = scenario.truth.engine;
  if (e.cart_static > 0.0 && e.cart_static < e.cart_coulomb) {
    throw InputError("truth.cart_static = " + format_toml_float(e.cart_static) +
                     " N must be 0 or >= truth.cart_coulomb = " + format_toml_float(e.cart_coulomb) + " N");
  }
  CartPoleParams& p = scenario.truth.params;
  if (!std::isnan(p.cart_mass) && !std::isnan(p.pole_mass) && !std::isnan(p.pole_length)) return;
  if (scenario.truth.urdf.empty()) scenario.truth.urdf = CARTPOLE_ASSET_DIR "/cartpole.urdf";
  const CartPoleParams urdf = load_urdf_serialized(scenario.truth.urdf);
  if (std::isnan(p.cart_mass)) p.cart_mass = urdf.cart_mass;
  if (std::isnan(p.pole_mass)) p.pole_mass = urdf.pole_mass;
  if (std::isnan(p.pole_length)) p.pole_length = urdf.pole_length;
}

std::unique_ptr<Plant> make_plant(const Scenario& s) {
  return s.plant_entry().make(s.selected_plant_params(), s.truth);
}

}  // namespace cartpole
