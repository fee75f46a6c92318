#include "cartpole/sim/rollout.h"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "cartpole/sim/disturbance.h"
#include "cartpole/sim/reference.h"

namespace cartpole {

std::string_view to_string(RolloutStatus status) {
  return status == RolloutStatus::kOk ? "ok" : "diverged";
}

namespace {

bool finite_state(const CartPoleState& s, bool has_cart) {
  const bool pole = std::isfinite(s.theta) && std::isfinite(s.theta_dot);
  return has_cart ? pole && std::isfinite(s.x) && std::isfinite(s.x_dot) : pole;
}

std::string describe_u(double u, double bound) {
  char text[160];
  if (std::isfinite(u)) {
    std::snprintf(text, sizeof text, "|u| = %.6g N exceeds sim.max_abs_u = %.6g N", std::abs(u), bound);
  } else {
    std::snprintf(text, sizeof text, "controller output u is %s", std::isnan(u) ? "NaN" : "infinite");
  }
  return text;
}

void log_row(Trajectory& tr, double t, const CartPoleState& s, const ReferenceSample& ref, double u,
             double delta, const ControllerTelemetry& tel) {
  const std::size_t r = tr.add_row();
  tr.set(r, Column::kT, t);
  tr.set(r, Column::kX, s.x);
  tr.set(r, Column::kXDot, s.x_dot);
  tr.set(r, Column::kTheta, s.theta);
  tr.set(r, Column::kThetaDot, s.theta_dot);
  tr.set(r, Column::kThetaRef, ref.value);
  tr.set(r, Column::kThetaRefDot, ref.rate);
  tr.set(r, Column::kU, u);
  tr.set(r, Column::kUCommand, u);
  tr.set(r, Column::kDelta, delta);
  tr.set(r, Column::kDeltaHat, tel.delta_hat);
  tr.set(r, Column::kS, tel.s);
  tr.set(r, Column::kSigma, tel.sigma);
  tr.set(r, Column::kRhoHat, tel.rho_hat);
  tr.set(r, Column::kBRegularized, tel.b_regularized ? 1.0 : 0.0);
}

}  // namespace

RolloutResult run_rollout(const Scenario& scenario, Plant& plant, Controller& controller) {
  const double period = scenario.sim.control_period;
  const double dt = scenario.sim.dt;
  const auto periods = static_cast<std::size_t>(std::llround(scenario.sim.duration / period));
  const auto substeps = static_cast<std::size_t>(std::llround(period / dt));

  RolloutResult result;
  result.trajectory.reserve(periods + 1);
  Disturbance disturbance(scenario.disturbance);
  plant.reset(scenario.initial);

  for (std::size_t k = 0; k <= periods; ++k) {
    const double t = static_cast<double>(k) * period;
    const CartPoleState state = plant.state();
    const Observation obs{t, state.x, state.x_dot, state.theta, state.theta_dot};
    const ReferenceSample ref = evaluate_reference(scenario.reference, t);
    if (k == 0) controller.reset(obs, ref);
    const double u = controller.update(obs, ref, period);
    const ControllerTelemetry telemetry = controller.telemetry();

    if (!std::isfinite(u) || std::abs(u) > scenario.sim.max_abs_u) {
      result.status = RolloutStatus::kDiverged;
      result.stopped_at = t;
      result.reason = describe_u(u, scenario.sim.max_abs_u);
      break;
    }
    if (telemetry.b_regularized) {
      ++result.regularization.active_samples;
      if (!result.regularization.first_active_at) result.regularization.first_active_at = t;
      result.regularization.last_active_at = t;
    }
    if (!result.first_half_pi_crossing && std::abs(state.theta) >= std::numbers::pi / 2) {
      result.first_half_pi_crossing = t;
    }
    if (k < periods) disturbance.begin_control_period();
    log_row(result.trajectory, t, state, ref, u,
            disturbance.evaluate(state.theta, state.theta_dot, t), telemetry);
    if (k == periods) break;

    for (std::size_t j = 0; j < substeps; ++j) {
      const double ts = t + static_cast<double>(j) * dt;
      const CartPoleState s = j == 0 ? state : plant.state();
      plant.step({u, disturbance.evaluate(s.theta, s.theta_dot, ts)}, dt);
    }
    const CartPoleState next = plant.state();
    if (!finite_state(next, plant.has_cart())) {
      result.status = RolloutStatus::kDiverged;
      result.stopped_at = static_cast<double>(k + 1) * period;
      result.reason = "plant state became non-finite (NaN or Inf)";
      break;
    }
  }
  return result;
}

}  // namespace cartpole
