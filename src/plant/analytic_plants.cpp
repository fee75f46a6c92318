#include "cartpole/plant/analytic_plants.h"

#include <cmath>
#include <limits>

namespace cartpole {

namespace {

CartPoleState advance(const CartPoleState& s, const CartPoleDerivative& d, double h) {
  return {s.x + h * d.x_dot, s.x_dot + h * d.x_ddot, s.theta + h * d.theta_dot,
          s.theta_dot + h * d.theta_ddot};
}

}  // namespace

CartPoleState rk4_step(const ExactModel& model, const CartPoleState& s,
                       const GeneralizedForce& q, double dt) {
  const CartPoleDerivative k1 = model.derivative(s, q);
  const CartPoleDerivative k2 = model.derivative(advance(s, k1, 0.5 * dt), q);
  const CartPoleDerivative k3 = model.derivative(advance(s, k2, 0.5 * dt), q);
  const CartPoleDerivative k4 = model.derivative(advance(s, k3, dt), q);
  const double w = dt / 6.0;
  return {s.x + w * (k1.x_dot + 2.0 * k2.x_dot + 2.0 * k3.x_dot + k4.x_dot),
          s.x_dot + w * (k1.x_ddot + 2.0 * k2.x_ddot + 2.0 * k3.x_ddot + k4.x_ddot),
          s.theta + w * (k1.theta_dot + 2.0 * k2.theta_dot + 2.0 * k3.theta_dot + k4.theta_dot),
          s.theta_dot +
              w * (k1.theta_ddot + 2.0 * k2.theta_ddot + 2.0 * k3.theta_ddot + k4.theta_ddot)};
}

PaperPlant::PaperPlant(const CartPoleParams& params) : model_(NominalKind::kPaper, params) {}

void PaperPlant::reset(const CartPoleState& initial) {
  theta_ = initial.theta;
  theta_dot_ = initial.theta_dot;
}

void PaperPlant::step(const PlantInput& input, double dt) {
  // theta_ddot = f + b u + Delta, eq. (32); RK4 with u and Delta held. f and
  // b together share one sin and cos of the stage's angle.
  const auto accel = [&](double th, double th_dot) {
    const NominalTerms terms = model_.terms(th, th_dot);
    return terms.f + terms.b * input.cart_force + input.pole_disturbance;
  };
  const double k1v = accel(theta_, theta_dot_);
  const double k1p = theta_dot_;
  const double k2v = accel(theta_ + 0.5 * dt * k1p, theta_dot_ + 0.5 * dt * k1v);
  const double k2p = theta_dot_ + 0.5 * dt * k1v;
  const double k3v = accel(theta_ + 0.5 * dt * k2p, theta_dot_ + 0.5 * dt * k2v);
  const double k3p = theta_dot_ + 0.5 * dt * k2v;
  const double k4v = accel(theta_ + dt * k3p, theta_dot_ + dt * k3v);
  const double k4p = theta_dot_ + dt * k3v;
  theta_ += dt / 6.0 * (k1p + 2.0 * k2p + 2.0 * k3p + k4p);
  theta_dot_ += dt / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
}

CartPoleState PaperPlant::state() const {
  constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
  return {kNone, kNone, theta_, theta_dot_};
}

void DoubleIntegratorPlant::reset(const CartPoleState& initial) {
  theta_ = initial.theta;
  theta_dot_ = initial.theta_dot;
}

void DoubleIntegratorPlant::step(const PlantInput& input, double dt) {
  // Exact for a constant acceleration over the step.
  const double accel = input.cart_force + input.pole_disturbance;
  theta_ += dt * theta_dot_ + 0.5 * dt * dt * accel;
  theta_dot_ += dt * accel;
}

CartPoleState DoubleIntegratorPlant::state() const {
  constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
  return {kNone, kNone, theta_, theta_dot_};
}

ExactPlant::ExactPlant(const CartPoleParams& params, const Friction& friction, double tip_mass)
    : model_(params, friction, tip_mass) {}

void ExactPlant::reset(const CartPoleState& initial) { state_ = initial; }

void ExactPlant::step(const PlantInput& input, double dt) {
  // The disturbance torque is computed once at the step's start state and held,
  // as the Bullet plant does.
  const GeneralizedForce q{input.cart_force,
                           model_.pole_torque_for_theta_accel(state_.theta, input.pole_disturbance)};
  state_ = rk4_step(model_, state_, q, dt);
}

PlantEntry paper_plant_entry() {
  PlantEntry e;
  e.name = "paper";
  e.description = "RK4 of the paper's eq. (32) with its b(x): the paper's own simulation, no cart";
  e.label = "paper model (32)";
  e.has_cart = false;
  e.make = [](const ParamSet&, const TruthSpec& truth) -> std::unique_ptr<Plant> {
    return std::make_unique<PaperPlant>(truth.params);
  };
  return e;
}

PlantEntry exact_plant_entry() {
  PlantEntry e;
  e.name = "exact";
  e.description = "RK4 of the exact rigid-body cart-pole equations, cart included";
  e.label = "exact rigid-body model";
  // Of the engine truth only the tip mass is in these equations; dry
  // friction and the other engine effects are not (docs/truth.md).
  e.make = [](const ParamSet&, const TruthSpec& truth) -> std::unique_ptr<Plant> {
    return std::make_unique<ExactPlant>(truth.params, truth.friction, truth.engine.tip_mass);
  };
  return e;
}

PlantEntry double_integrator_plant_entry() {
  PlantEntry e;
  e.name = "double-integrator";
  e.description = "theta_ddot = u + Delta (f = 0, b = 1), where the fixed-time theory applies; no cart";
  e.label = "double integrator";
  e.has_cart = false;
  e.make = [](const ParamSet&, const TruthSpec&) -> std::unique_ptr<Plant> {
    return std::make_unique<DoubleIntegratorPlant>();
  };
  return e;
}

}  // namespace cartpole
