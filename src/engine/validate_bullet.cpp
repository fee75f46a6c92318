#include <algorithm>
#include <cmath>
#include <cstdio>

#include "cartpole/model/nominal_model.h"
#include "cartpole/model/pole_body.h"
#include "cartpole/plant/analytic_plants.h"
#include "cartpole/plant/bullet_plant.h"
#include "validate_engine_truth.h"

namespace cartpole {

namespace {

// theta_ddot at `s` under `input`, from one tiny step [rad/s^2].
double theta_accel(Plant& plant, const CartPoleState& s, const PlantInput& input) {
  constexpr double kTiny = 1e-6;
  plant.reset(s);
  plant.step(input, kTiny);
  return (plant.state().theta_dot - s.theta_dot) / kTiny;
}

// Dry friction (btMultiBodyJointMotor) against rigid-body results: with the
// pole held by pivot friction the cart-pole slides as one mass and Coulomb
// friction mu decelerates it at mu / (m_c + m_p); stiction holds the cart
// under 0.9 of the static limit; energy never rises with friction only.
void add_dry_friction_checks(const CartPoleParams& truth, double dt, double duration,
                             ValidationReport& report) {
  const double pi = std::acos(-1.0);
  const long steps = std::llround(duration / dt);
  EngineTruth slide;
  slide.cart_coulomb = 0.2 * truth.total_mass() * truth.gravity;  // a = 0.2 g
  slide.pivot_coulomb = 10.0 * truth.pole_mass * truth.gravity * truth.half_length();
  BulletPlant plant(truth, Friction{}, BulletIntegrator::kRk4, slide);
  const double a = slide.cart_coulomb / truth.total_mass();
  const double v0 = std::min(1.0, 0.5 * a * duration);  // stops at half the duration
  plant.reset({0.0, v0, pi, 0.0});
  double worst = 0.0;
  for (long k = 1; k <= steps; ++k) {
    plant.step({0.0, 0.0}, dt);
    worst = std::max(worst, std::abs(plant.state().x_dot - std::max(0.0, v0 - a * dt * static_cast<double>(k))));
  }
  report.checks.push_back({"cart Coulomb 0.2 (m_c+m_p) g, pole held: x_dot vs v0 - mu t/(m_c+m_p)", worst, 1e-9, "m/s"});

  EngineTruth stick;
  stick.cart_coulomb = 0.5 * slide.cart_coulomb;
  stick.cart_static = slide.cart_coulomb;
  stick.pivot_coulomb = slide.pivot_coulomb;
  BulletPlant held(truth, Friction{}, BulletIntegrator::kRk4, stick);
  held.reset({0.0, 0.0, pi, 0.0});
  double moved = 0.0;
  for (long k = 0; k < steps; ++k) {
    held.step({0.9 * stick.cart_static, 0.0}, dt);
    moved = std::max(moved, std::abs(held.state().x));
  }
  report.checks.push_back({"cart stiction under 0.9 cart_static: max abs x", moved, 1e-12, "m"});

  EngineTruth both;
  both.cart_coulomb = 0.05 * truth.total_mass() * truth.gravity;
  both.pivot_coulomb = 0.02 * truth.pole_mass * truth.gravity * truth.half_length();
  BulletPlant swing(truth, Friction{}, BulletIntegrator::kRk4, both);
  const ExactModel model(truth);
  swing.reset({0.0, 0.5, 1.0, 0.0});
  const double e0 = model.energy(swing.state());
  double previous = e0, rise = 0.0;
  for (long k = 0; k < steps; ++k) {
    swing.step({0.0, 0.0}, dt);
    const double now = model.energy(swing.state());
    rise = std::max(rise, (now - previous) / std::abs(e0));
    previous = now;
  }
  report.checks.push_back({"dry friction only, swing from theta = 1.0: largest one-step energy rise", rise,
                           1e-12, "relative"});
}

// A tip mass m_t = m_p / 2 against the rod with a point mass, by hand:
// hanging, linearized, cart free, omega^2 = S g / (J - S^2 / (m_c + M)) with
// S = m_p l + m_t 2l, J = (4/3) m_p l^2 + m_t (2l)^2, M = m_p + m_t. The
// period is measured from upward zero crossings of theta - pi (linearly
// interpolated) over the duration, or four periods if that is longer.
void add_tip_mass_check(const CartPoleParams& truth, double dt, double duration, ValidationReport& report) {
  const double pi = std::acos(-1.0);
  EngineTruth tip;
  tip.tip_mass = 0.5 * truth.pole_mass;
  BulletPlant plant(truth, Friction{}, BulletIntegrator::kRk4, tip);
  const PoleBody pole{truth.pole_mass, truth.pole_length, tip.tip_mass};
  const double s = pole.first_moment();
  const double j = pole.hinge_inertia();
  const double period = 2.0 * pi / std::sqrt(s * truth.gravity / (j - s * s / (truth.total_mass() + tip.tip_mass)));
  const double phi0 = 0.01;
  plant.reset({0.0, 0.0, pi + phi0, 0.0});
  UpwardCrossings crossings(phi0);
  const double window = std::max(duration, 4.0 * period);  // at least three whole periods
  for (long k = 0; k < std::llround(window / dt); ++k) {
    plant.step({0.0, 0.0}, dt);
    crossings.add(k, plant.state().theta - pi, dt);
  }
  const double measured = crossings.mean_period();
  report.checks.push_back({check_label("tip mass m_p/2, hanging: period vs rod + point mass %.4f s", period),
                           std::abs(measured - period) / period, 1e-4, "relative"});
}

}  // namespace

ValidationReport run_bullet_validation(const CartPoleParams& truth, double dt, double duration) {
  ValidationReport report;
  BulletPlant bullet(truth, Friction{}, BulletIntegrator::kRk4);
  BulletPlant euler(truth, Friction{}, BulletIntegrator::kEuler);
  ExactPlant exact(truth, Friction{});
  const auto no_force = [](double) { return 0.0; };

  // Free swing: RK4 in Bullet is RK4 of the same equations, so the gap is
  // round-off (measured ~1e-12 rad over 10 s).
  const CartPoleState swings[] = {{0.0, 0.0, 0.3, 0.0}, {0.2, -0.5, 1.0, 2.0}, {0.0, 1.0, 2.8, -3.0}};
  for (const CartPoleState& s : swings) {
    const Deviation d = compare_plants(bullet, exact, s, dt, duration, no_force);
    report.checks.push_back({check_label("free swing from theta = %.1f: theta, bullet vs exact", s.theta), d.theta, 1e-9, "rad"});
    report.checks.push_back({check_label("free swing from theta = %.1f: x, bullet vs exact", s.theta), d.x, 1e-9, "m"});
  }
  // Forced sine input on the cart.
  const auto sine = [](double t) { return 2.0 * std::sin(5.0 * t); };
  const Deviation forced = compare_plants(bullet, exact, {0.0, 0.0, 0.3, 0.0}, dt, duration, sine);
  report.checks.push_back({"forced 2 sin(5t) N: theta, bullet vs exact", forced.theta, 1e-9, "rad"});
  report.checks.push_back({"forced 2 sin(5t) N: x, bullet vs exact", forced.x, 1e-9, "m"});

  // Energy in a free swing of the Bullet plant.
  const ExactModel model(truth);
  bullet.reset({0.0, 0.0, 1.0, 0.0});
  const double e0 = model.energy(bullet.state());
  double drift = 0.0;
  for (long k = 0; k < std::llround(duration / dt); ++k) {
    bullet.step({0.0, 0.0}, dt);
    drift = std::max(drift, std::abs(model.energy(bullet.state()) - e0) / std::abs(e0));
  }
  report.checks.push_back({"energy drift, free swing from theta = 1.0", drift, 1e-9, "relative"});

  // Input gain: magnitude against the exact model, sign against the paper's b.
  const NominalModel paper(NominalKind::kPaper, truth);
  for (double theta : {-1.2, -0.5, 0.0, 0.5, 1.2, 2.0}) {
    const CartPoleState s{0.0, 0.0, theta, 0.0};
    const double gain = theta_accel(bullet, s, {1.0, 0.0}) - theta_accel(bullet, s, {0.0, 0.0});
    const double expected = model.input_gain(theta);
    report.checks.push_back({check_label("input gain at theta = %.1f vs exact", theta),
                             std::abs(gain - expected) / std::abs(expected), 1e-5, "relative"});
    report.checks.push_back({check_label("input gain sign at theta = %.1f vs paper b", theta),
                             (gain > 0) == (paper.b(theta) > 0) ? 0.0 : 1.0, 0.0, "0 = same sign"});
  }
  // The pole disturbance adds exactly Delta to theta_ddot.
  for (double theta : {-0.8, 0.3, 1.3}) {
    const CartPoleState s{0.0, 0.5, theta, -1.0};
    const double added = theta_accel(bullet, s, {2.0, 0.7}) - theta_accel(bullet, s, {2.0, 0.0});
    report.checks.push_back({check_label("disturbance 0.7 rad/s^2 added to theta_ddot at theta = %.1f", theta),
                             std::abs(added - 0.7), 1e-6, "rad/s^2"});
  }
  // Bullet's default (semi-implicit Euler) integrator: first order, bound from
  // its measured constant (<= 500 rad/s per unit dt on these swings).
  const Deviation euler_gap = compare_plants(euler, exact, {0.0, 0.0, 0.3, 0.0}, dt, duration, no_force);
  report.checks.push_back({"Euler integrator from theta = 0.3: theta vs exact (first order)", euler_gap.theta,
                           500.0 * dt, "rad"});
  add_dry_friction_checks(truth, dt, duration, report);
  add_tip_mass_check(truth, dt, duration, report);
  add_end_stop_checks(truth, dt, report);
  add_flexible_pole_checks(truth, dt, duration, report);
  add_pole_contact_check(truth, dt, report);
  return report;
}

}  // namespace cartpole
