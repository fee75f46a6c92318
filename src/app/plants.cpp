#include "cartpole/app/plants.h"

#include <cmath>
#include <cstdio>
#include <mutex>

#include "cartpole/base/errors.h"
#include "cartpole/base/number_format.h"
#include "cartpole/model/flexible_pole.h"
#include "cartpole/model/urdf_truth.h"
#include "cartpole/plant/truth_rules.h"

namespace cartpole {

namespace {

// load_urdf_truth swaps urdfdom's process-wide log handler while it
// parses; parallel sweeps resolve truths concurrently, so parses take turns.
UrdfTruth load_urdf_serialized(const std::string& path) {
  static std::mutex urdf_parse;
  const std::lock_guard<std::mutex> lock(urdf_parse);
  return load_urdf_truth(path);
}

void fill(double& value, double from_urdf) {
  if (std::isnan(value)) value = from_urdf;
}

// Whether the URDF must be read: a value is left to it, or the scenario names
// a file that `resolved` (if any) was not resolved from.
bool needs_file(const TruthSpec& t, const TruthSpec* resolved) {
  return std::isnan(t.params.cart_mass) || std::isnan(t.params.pole_mass) || std::isnan(t.params.pole_length) ||
         std::isnan(t.friction.cart_viscous) || std::isnan(t.friction.pivot_viscous) ||
         std::isnan(t.engine.cart_coulomb) || std::isnan(t.engine.pivot_coulomb) || std::isnan(t.engine.tip_mass) ||
         (!t.urdf.empty() && (resolved == nullptr || t.urdf != resolved->urdf));
}

// A flexible pole's first bending mode must be one that sim.dt resolves
// (model/flexible_pole.h), once the truth keeps its rules.
void check_bending_resolved(const Scenario& scenario) {
  const EngineTruth& e = scenario.truth.engine;
  if (!e.is_flexible()) return;
  const CartPoleParams& p = scenario.truth.params;
  const double limit = max_bending_hz({p.pole_mass, p.pole_length, e.tip_mass}, static_cast<int>(e.pole_segments),
                                      e.pole_damping_ratio, scenario.sim.dt);
  if (e.pole_bending_hz > limit) {
    char bound[32];
    std::snprintf(bound, sizeof bound, "%.4g", limit);
    throw InputError("truth.pole_bending_hz = " + format_toml_float(e.pole_bending_hz) + " Hz is above " + bound +
                     " Hz, the most that sim.dt = " + format_toml_float(scenario.sim.dt) +
                     " s resolves with truth.pole_segments = " + std::to_string(e.pole_segments) +
                     " (lower it, or sim.dt, or the segments)");
  }
}

}  // namespace

void resolve_truth(Scenario& scenario, const TruthSpec* resolved) {
  TruthSpec& t = scenario.truth;
  if (needs_file(t, resolved)) {
    if (t.urdf.empty()) t.urdf = CARTPOLE_ASSET_DIR "/cartpole.urdf";
    const UrdfTruth urdf = load_urdf_serialized(t.urdf);
    fill(t.params.cart_mass, urdf.params.cart_mass);
    fill(t.params.pole_mass, urdf.params.pole_mass);
    fill(t.params.pole_length, urdf.params.pole_length);
    fill(t.friction.cart_viscous, urdf.friction.cart_viscous);
    fill(t.friction.pivot_viscous, urdf.friction.pivot_viscous);
    fill(t.engine.cart_coulomb, urdf.cart_coulomb);
    fill(t.engine.pivot_coulomb, urdf.pivot_coulomb);
    fill(t.engine.tip_mass, urdf.tip_mass);
    if (t.engine.pole_segments == 1) t.engine.pole_segments = urdf.pole_segments;
  }
  if (std::string broken = broken_truth_rule(t.params, t.engine); !broken.empty()) throw InputError(broken);
  check_bending_resolved(scenario);
}

std::unique_ptr<Plant> make_plant(const RunPlan& plan) {
  return plan.plant->make(plan.scenario.selected_plant_params(), plan.plant_truth);
}

}  // namespace cartpole
