#include "scenario_schema.h"

namespace cartpole {

namespace {

constexpr Range kPositiveOrUrdf{0.0, kInfinity, true, true, true};
constexpr Range kNonNegativeOrUrdf{0.0, kInfinity, false, true, true};
// More segments than this resolve nothing a controller could feel and cost
// a step each.
constexpr std::uint64_t kMaxPoleSegments = 32;

void visit_body(ParamVisitor& v, const std::string& table, CartPoleParams& p, const Range& mass) {
  v.real(table + ".cart_mass", p.cart_mass, mass, "kg");
  v.real(table + ".pole_mass", p.pole_mass, mass, "kg");
  v.real(table + ".pole_length", p.pole_length, mass, "m (full length 2l)");
  v.real(table + ".gravity", p.gravity, kPositive, "m/s^2");
}

// `key` selects one entry of `list` by name; then every entry's parameters
// are visited under "<table>.<name>.".
template <class Entry>
void visit_tables(ParamVisitor& v, const std::string& table, Selection& selection,
                  const ComponentList<Entry>& list) {
  for (std::size_t i = 0; i < list.entries().size(); ++i) {
    PrefixedVisitor prefixed(v, table + "." + list.entries()[i].name + ".");
    selection.params.at(i).visit(prefixed);
  }
}

template <class Entry>
void visit_selection(ParamVisitor& v, const std::string& key, const std::string& table,
                     Selection& selection, const ComponentList<Entry>& list) {
  int index = static_cast<int>(list.index_of(selection.name));
  v.choice(key, index, list.names());
  selection.name = list.entries().at(static_cast<std::size_t>(index)).name;
  visit_tables(v, table, selection, list);
}

}  // namespace

void visit_scenario(Scenario& s, ParamVisitor& v) {
  const Registry& r = *s.registry;
  v.real("sim.duration", s.sim.duration, kPositive, "s");
  v.real("sim.dt", s.sim.dt, Range{0.0, 0.1, true, false}, "s");
  v.real("sim.control_period", s.sim.control_period, Range{0.0, 1.0, true, false}, "s");
  v.real("sim.max_abs_u", s.sim.max_abs_u, kPositive, "N");
  int plant = static_cast<int>(r.plants.index_of(s.plant.name));
  v.choice("sim.plant", plant, r.plants.names());
  s.plant.name = r.plants.entries().at(static_cast<std::size_t>(plant)).name;

  v.real("initial.x", s.initial.x, kAnyReal, "m");
  v.real("initial.x_dot", s.initial.x_dot, kAnyReal, "m/s");
  v.real("initial.theta", s.initial.theta, kAnyReal, "rad");
  v.real("initial.theta_dot", s.initial.theta_dot, kAnyReal, "rad/s");

  visit_selection(v, "controller.name", "controller", s.controller, r.controllers);

  visit_choice(v, "nominal.model", s.nominal.kind, {"paper", "exact", "double-integrator"});
  visit_body(v, "nominal", s.nominal.params, kPositive);

  v.text("truth.urdf", s.truth.urdf);
  visit_body(v, "truth", s.truth.params, kPositiveOrUrdf);
  v.real("truth.cart_viscous", s.truth.friction.cart_viscous, kNonNegativeOrUrdf,
         "N s/m, nan = the URDF slider's <dynamics damping>");
  v.real("truth.pivot_viscous", s.truth.friction.pivot_viscous, kNonNegativeOrUrdf,
         "N m s/rad, nan = the URDF pivot's <dynamics damping>");
  // Engine-only truth (docs/truth.md); 0 = off, the exact plant ignores it.
  v.real("truth.cart_coulomb", s.truth.engine.cart_coulomb, kNonNegativeOrUrdf,
         "N, dry friction, nan = the URDF slider's <dynamics friction>, bullet only");
  v.real("truth.cart_static", s.truth.engine.cart_static, kNonNegative,
         "N, stiction >= cart_coulomb, 0 = cart_coulomb, bullet only");
  v.real("truth.pivot_coulomb", s.truth.engine.pivot_coulomb, kNonNegativeOrUrdf,
         "N m, dry friction, nan = the URDF pivot's <dynamics friction>, bullet only");
  v.real("truth.tip_mass", s.truth.engine.tip_mass, kNonNegativeOrUrdf,
         "kg, point mass at the pole tip, nan = the URDF's tip links, bullet and exact");
  // 1 (the default) lets a segmented URDF decide; any other value overrides it.
  v.integer("truth.pole_segments", s.truth.engine.pole_segments, 1, kMaxPoleSegments);
  v.real("truth.pole_bending_hz", s.truth.engine.pole_bending_hz, kNonNegative,
         "Hz, first bending mode (pivot clamped), needed when pole_segments > 1, bullet only");
  v.real("truth.pole_damping_ratio", s.truth.engine.pole_damping_ratio, Range{0.0, 1.0, false, false},
         "of the first bending mode, bullet only");
  v.boolean("truth.pole_contact", s.truth.engine.pole_contact);
  v.real("truth.pivot_height", s.truth.engine.pivot_height, kPositive, "m, pivot above the rail top, bullet only");

  visit_selection(v, "reference.kind", "reference", s.reference, r.references);

  // [disturbance]'s own keys before its sub-tables, so scenario.toml has one [disturbance].
  int kind = static_cast<int>(r.disturbances.index_of(s.disturbance.name));
  v.choice("disturbance.kind", kind, r.disturbances.names());
  v.integer("disturbance.seed", s.disturbance_seed, 0, kTomlIntegerMax);
  visit_choice(v, "disturbance.channel", s.disturbance_channel, {"pole", "cart_force"});
  s.disturbance.name = r.disturbances.entries().at(static_cast<std::size_t>(kind)).name;
  visit_tables(v, "disturbance", s.disturbance, r.disturbances);

  visit_tables(v, "plant", s.plant, r.plants);

  v.real("actuator.u_max", s.actuator.u_max, kNonNegative, "N, 0 = no saturation");
  v.real("actuator.gain", s.actuator.gain, Range{0.0, 10.0, true, false}, "force per unit of command, N/N");
  v.real("actuator.lag", s.actuator.lag, kNonNegative, "s, 0 = no lag");
  v.integer("actuator.delay_periods", s.actuator.delay_periods, 0, 100000);
  v.real("sensor.theta_noise", s.sensor.theta_noise, kNonNegative, "rad, standard deviation");
  v.real("sensor.theta_dot_noise", s.sensor.theta_dot_noise, kNonNegative, "rad/s, standard deviation");
  v.real("sensor.theta_resolution", s.sensor.theta_resolution, kNonNegative, "rad, 0 = continuous");
  v.integer("sensor.seed", s.sensor.seed, 0, kTomlIntegerMax);
  v.real("track.half_length", s.track.half_length, kNonNegative, "m, 0 = endless");
  visit_choice(v, "track.end_stop", s.track.end_stop, {"stop", "bumper"});
  v.real("track.restitution", s.track.restitution, Range{0.0, 1.0, false, false}, "rebound / impact speed, bumper only");
  visit_choice(v, "task.kind", s.task, {"track", "balance", "swing_up"});
  for (const BoundInfo& b : kBounds) {
    v.real(std::string("constraints.") + b.key, s.constraints[b.bound], kNonNegative,
           std::string(b.unit) + ", bound on " + b.what + ", 0 = none");
  }
  v.real("metrics.settle_band", s.metrics.settle_band, kPositive, "rad");
  v.integer("log.every", s.log.every, 0, 100000000);
}

}  // namespace cartpole
