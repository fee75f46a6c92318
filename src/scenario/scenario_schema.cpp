#include "scenario_schema.h"

#include <cmath>
#include <limits>
#include <sstream>

namespace cartpole {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Common ranges.
constexpr Range kPositive{0.0, kInf, true, true};
constexpr Range kNonNegative{0.0, kInf, false, true};
constexpr Range kAny{-kInf, kInf, true, true};
constexpr Range kUnitOpen{0.0, 1.0, true, true};
constexpr Range kAboveOne{1.0, kInf, true, true};
constexpr Range kPositiveOrUrdf{0.0, kInf, true, true, true};

template <class Enum>
void visit_choice(FieldVisitor& v, const std::string& key, Enum& value,
                  std::initializer_list<std::string_view> names) {
  int index = static_cast<int>(value);
  v.choice(key, index, names);
  value = static_cast<Enum>(index);
}

void visit_body(FieldVisitor& v, const std::string& table, CartPoleParams& p, const Range& mass) {
  v.real(table + ".cart_mass", p.cart_mass, mass, "kg");
  v.real(table + ".pole_mass", p.pole_mass, mass, "kg");
  v.real(table + ".pole_length", p.pole_length, mass, "m (full length 2l)");
  v.real(table + ".gravity", p.gravity, kPositive, "m/s^2");
}

void visit_aftsmc_do(FieldVisitor& v, AftsmcDoParams& p) {
  const std::string t = "controller.aftsmc-do.";
  v.real(t + "alpha1", p.alpha1, kPositive, "1/s (17)");
  v.real(t + "alpha2", p.alpha2, kPositive, "(17)");
  v.real(t + "p", p.p, kPositive, "(17), p > q");
  v.real(t + "q", p.q, kPositive, "(17), q < p");
  v.real(t + "k1", p.k1, kPositive, "(19)");
  v.real(t + "k2", p.k2, kPositive, "(19)");
  v.real(t + "gamma1", p.gamma1, kUnitOpen, "(19)");
  v.real(t + "gamma2", p.gamma2, kAboveOne, "(19)");
  v.real(t + "tau", p.tau, kPositive, "s (16)");
  v.real(t + "delta", p.delta, kPositive, "rad/s^2 (21)");
  v.real(t + "rho_max", p.rho_max, kPositive, "rad/s^2 (23)");
  v.real(t + "chi", p.chi, kPositive, "(25)");
  v.real(t + "rho_hat0", p.rho_hat0, kNonNegative, "rad/s^2, < rho_max");
  v.real(t + "b_floor", p.b_floor, kUnitOpen, "fraction of |b(0)|");
  visit_choice(v, t + "law", p.law, {"corrected", "printed"});
}

void visit_afotvsmc(FieldVisitor& v, AfotvsmcParams& p) {
  const std::string t = "controller.afotvsmc.";
  v.real(t + "k", p.k, kPositive, "1/s (3)");
  v.real(t + "c1", p.c1, kPositive, "(5)");
  v.real(t + "c2", p.c2, kPositive, "(5)");
  v.real(t + "eta", p.eta, kUnitOpen, "(5)");
  v.real(t + "a", p.a, kNonNegative, "(8)");
  v.real(t + "chi", p.chi, kPositive, "(9)");
  v.real(t + "nu", p.nu, kNonNegative, "(9)");
  v.real(t + "t_f", p.t_f, kPositive, "s (4)");
  v.real(t + "rho_hat0", p.rho_hat0, kNonNegative, "(9)");
  v.real(t + "b_floor", p.b_floor, kUnitOpen, "fraction of |b(0)|");
}

}  // namespace

bool Range::contains(double v) const {
  if (std::isnan(v)) return allow_nan;
  if (std::isinf(v)) return false;
  const bool above = lo_open ? v > lo : v >= lo;
  const bool below = hi_open ? v < hi : v <= hi;
  return above && below;
}

std::string Range::describe() const {
  std::ostringstream out;
  out << "a finite number in " << (lo_open ? '(' : '[');
  if (std::isinf(lo)) out << "-inf"; else out << lo;
  out << ", ";
  if (std::isinf(hi)) out << "inf"; else out << hi;
  out << (hi_open ? ')' : ']');
  if (allow_nan) out << ", or nan to take it from the URDF";
  return out.str();
}

void visit_scenario(Scenario& s, FieldVisitor& v) {
  v.real("sim.duration", s.sim.duration, kPositive, "s");
  v.real("sim.dt", s.sim.dt, Range{0.0, 0.1, true, false}, "s");
  v.real("sim.control_period", s.sim.control_period, Range{0.0, 1.0, true, false}, "s");
  v.real("sim.max_abs_u", s.sim.max_abs_u, kPositive, "N");
  visit_choice(v, "sim.plant", s.sim.plant, {"paper", "exact", "bullet", "double-integrator"});

  v.real("initial.x", s.initial.x, kAny, "m");
  v.real("initial.x_dot", s.initial.x_dot, kAny, "m/s");
  v.real("initial.theta", s.initial.theta, kAny, "rad");
  v.real("initial.theta_dot", s.initial.theta_dot, kAny, "rad/s");

  visit_choice(v, "controller.name", s.controller, {"aftsmc-do", "afotvsmc", "passive", "open-loop"});
  visit_aftsmc_do(v, s.aftsmc_do);
  visit_afotvsmc(v, s.afotvsmc);
  v.real("controller.open-loop.amplitude", s.open_loop.amplitude, kAny, "N");
  v.real("controller.open-loop.omega", s.open_loop.omega, kNonNegative, "rad/s");

  visit_choice(v, "nominal.model", s.nominal.kind, {"paper", "exact", "double-integrator"});
  visit_body(v, "nominal", s.nominal.params, kPositive);

  v.text("truth.urdf", s.truth.urdf);
  visit_body(v, "truth", s.truth.params, kPositiveOrUrdf);
  v.real("truth.cart_viscous", s.truth.friction.cart_viscous, kNonNegative, "N s/m");
  v.real("truth.pivot_viscous", s.truth.friction.pivot_viscous, kNonNegative, "N m s/rad");

  visit_choice(v, "reference.kind", s.reference.kind, {"paper", "constant", "step", "sine"});
  v.real("reference.value", s.reference.value, kAny, "rad");
  v.real("reference.before", s.reference.before, kAny, "rad");
  v.real("reference.after", s.reference.after, kAny, "rad");
  v.real("reference.step_time", s.reference.step_time, kNonNegative, "s");
  v.real("reference.offset", s.reference.offset, kAny, "rad");
  v.real("reference.amplitude", s.reference.amplitude, kAny, "rad");
  v.real("reference.omega", s.reference.omega, kNonNegative, "rad/s");

  visit_choice(v, "disturbance.kind", s.disturbance.kind, {"paper", "zero", "constant", "sine"});
  v.integer("disturbance.seed", s.disturbance.seed);
  v.real("disturbance.rand_scale", s.disturbance.rand_scale, kAny, "rad/s^2");
  v.real("disturbance.value", s.disturbance.value, kAny, "rad/s^2");
  v.real("disturbance.amplitude", s.disturbance.amplitude, kAny, "rad/s^2");
  v.real("disturbance.omega", s.disturbance.omega, kNonNegative, "rad/s");
  visit_choice(v, "disturbance.channel", s.disturbance_channel, {"pole", "cart_force"});

  visit_choice(v, "bullet.integrator", s.bullet.integrator, {"rk4", "euler"});

  v.real("actuator.u_max", s.actuator.u_max, kNonNegative, "N, 0 = no saturation");
  v.real("actuator.lag", s.actuator.lag, kNonNegative, "s, 0 = no lag");
  v.integer("actuator.delay_periods", s.actuator.delay_periods);
  v.real("sensor.theta_noise", s.sensor.theta_noise, kNonNegative, "rad, standard deviation");
  v.real("sensor.theta_dot_noise", s.sensor.theta_dot_noise, kNonNegative, "rad/s, standard deviation");
  v.real("sensor.theta_resolution", s.sensor.theta_resolution, kNonNegative, "rad, 0 = continuous");
  v.integer("sensor.seed", s.sensor.seed);
  v.real("track.half_length", s.track.half_length, kNonNegative, "m, 0 = endless");
  v.real("metrics.settle_band", s.metrics.settle_band, kPositive, "rad");
}

}  // namespace cartpole
