#include "cartpole/sim/rollout.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <numbers>
#include <span>
#include <vector>

#include "cartpole/control/sliding_math.h"
#include "cartpole/model/nominal_model.h"
#include "cartpole/sim/actuator.h"
#include "cartpole/sim/disturbance.h"
#include "cartpole/sim/reference.h"
#include "cartpole/sim/sensor.h"

namespace cartpole {

std::string_view to_string(RolloutStatus status) {
  switch (status) {
    case RolloutStatus::kOk: return "ok";
    case RolloutStatus::kDiverged: return "diverged";
    case RolloutStatus::kTrackLimit: return "track_limit";
    case RolloutStatus::kInterrupted: return "interrupted";
  }
  return "?";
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

// The plant input for Delta [rad/s^2] through the chosen channel: exactly
// Delta on theta_ddot, or the cart force F_d = Delta / b_true(theta) whose
// gain is floored like the controllers' at 2% of |b_true(0)| near pi/2.
PlantInput disturbed_input(DisturbanceChannel channel, const Plant& plant, double force, double delta,
                           double theta, double gain_floor) {
  if (channel == DisturbanceChannel::kPole) return {force, delta};
  bool floored = false;
  return {force + delta / regularized_gain(plant.input_gain(theta), gain_floor, floored), 0.0};
}

// After the run: the lumped uncertainty as the controller's observer sees it,
// (1)'s Delta = x2_dot - f - b u with x2_dot the mean over each period, u the
// controller's command and b its (regularised) nominal gain. On the paper
// plant with the paper model it is eq. (33)'s Delta; on exact and bullet it
// adds the model error (e.g. the 1.1x input gain), and with an actuator
// model the actuator's effect. A controller without a nominal model is
// measured against the scenario's [nominal] model (config.nominal), unfloored. No cost in the
// loop.
void log_lumped_disturbance(const RolloutConfig& config, const Controller& controller, Trajectory& tr) {
  const NominalModel& model =
      controller.nominal_model() != nullptr ? *controller.nominal_model() : config.nominal;
  const double floor = controller.b_floor();
  const double period = config.control_period;
  for (std::size_t k = 0; k + 1 < tr.rows(); ++k) {
    const double theta = tr.get(k, Column::kTheta);
    const double theta_dot = tr.get(k, Column::kThetaDot);
    const double accel = (tr.get(k + 1, Column::kThetaDot) - theta_dot) / period;
    bool regularized = false;
    const double b = regularized_gain(model.b(theta), floor, regularized);
    tr.set(k, Column::kDeltaLumped,
           accel - model.f(theta, theta_dot) - b * tr.get(k, Column::kUCommand));
  }
}

// One row: the loop's columns, then the controller's signals.
void log_row(Trajectory& tr, double t, const CartPoleState& s, const Observation& obs,
             const ReferenceSample& ref, double u, double u_command, double delta, bool regularized,
             std::span<const double> telemetry) {
  const std::size_t r = tr.add_row();
  tr.set(r, Column::kT, t);
  tr.set(r, Column::kX, s.x);
  tr.set(r, Column::kXDot, s.x_dot);
  tr.set(r, Column::kTheta, s.theta);
  tr.set(r, Column::kThetaDot, s.theta_dot);
  tr.set(r, Column::kXMeas, obs.x);
  tr.set(r, Column::kXDotMeas, obs.x_dot);
  tr.set(r, Column::kThetaMeas, obs.theta);
  tr.set(r, Column::kThetaDotMeas, obs.theta_dot);
  tr.set(r, Column::kThetaRef, ref.value);
  tr.set(r, Column::kThetaRefDot, ref.rate);
  tr.set(r, Column::kU, u);
  tr.set(r, Column::kUCommand, u_command);
  tr.set(r, Column::kDelta, delta);
  tr.set(r, Column::kBRegularized, regularized ? 1.0 : 0.0);
  for (std::size_t i = 0; i < telemetry.size(); ++i) tr.set(r, kBaseColumnCount + i, telemetry[i]);
}

std::vector<std::string> signal_names(const Controller& controller) {
  std::vector<std::string> names;
  for (const SignalSpec& signal : controller.signals()) names.emplace_back(signal.name);
  return names;
}

}  // namespace

RolloutResult run_rollout(const RolloutConfig& config, Plant& plant, Controller& controller,
                          const Reference& reference, Disturbance& disturbance, const RolloutOptions& options) {
  const double period = config.control_period;
  const double dt = config.dt;
  const auto periods = static_cast<std::size_t>(std::llround(config.duration / period));
  const auto substeps = static_cast<std::size_t>(std::llround(period / dt));
  const double gain_floor = 0.02 * std::abs(plant.input_gain(0.0));
  const double track = plant.has_cart() ? config.track_half_length : 0.0;
  const DisturbanceChannel channel = config.channel;

  RolloutResult result{Trajectory(signal_names(controller))};
  result.trajectory.reserve(periods + 1);
  Sensor sensor(config.sensor);
  Actuator actuator(config.actuator);
  std::vector<double> telemetry(controller.signals().size());
  plant.reset(config.initial);
  double applied = 0.0;  // actuator output at the period's start [N]

  for (std::size_t k = 0; k <= periods; ++k) {
    const double t = static_cast<double>(k) * period;
    if (options.stop != nullptr && options.stop->load(std::memory_order_relaxed)) {
      result.status = RolloutStatus::kInterrupted;
      result.stopped_at = t;
      result.reason = "interrupted by a signal";
      break;
    }
    const CartPoleState state = plant.state();
    const Observation obs = sensor.measure(t, state);
    const ReferenceSample ref = reference.evaluate(t);
    if (k == 0) controller.reset(obs, ref);
    const double u_command = controller.update(obs, ref, period);
    controller.telemetry(telemetry);
    const bool regularized = controller.b_regularized();

    if (!std::isfinite(u_command) || std::abs(u_command) > config.max_abs_u) {
      // The failing sample is logged with its state and command; no force
      // was applied (u empty), so nothing after it is simulated.
      result.status = RolloutStatus::kDiverged;
      result.stopped_at = t;
      result.reason = describe_u(u_command, config.max_abs_u);
      log_row(result.trajectory, t, state, obs, ref, std::numeric_limits<double>::quiet_NaN(), u_command,
              disturbance.evaluate(state.theta, state.theta_dot, t), regularized, telemetry);
      break;
    }
    if (regularized) {
      ++result.regularization.active_samples;
      if (!result.regularization.first_active_at) result.regularization.first_active_at = t;
      result.regularization.last_active_at = t;
    }
    if (!result.first_half_pi_crossing && std::abs(state.theta) >= std::numbers::pi / 2) {
      result.first_half_pi_crossing = t;
    }
    if (k < periods) disturbance.begin_control_period();
    const double delayed = actuator.push_command(u_command);
    const double delta = disturbance.evaluate(state.theta, state.theta_dot, t);
    // Physics of period k. The row logs the force and Delta of its first substep.
    for (std::size_t j = 0; j < substeps && k < periods; ++j) {
      const double force = actuator.apply(delayed, dt);
      const CartPoleState s = j == 0 ? state : plant.state();
      const double d = j == 0 ? delta
                              : disturbance.evaluate(s.theta, s.theta_dot, t + static_cast<double>(j) * dt);
      if (j == 0) applied = force;
      plant.step(disturbed_input(channel, plant, force, d, s.theta, gain_floor), dt);
    }
    if (k == periods) applied = actuator.apply(delayed, 0.0);  // the force at t_N, no time passes
    log_row(result.trajectory, t, state, obs, ref, applied, u_command, delta, regularized, telemetry);
    if (k == periods) break;

    const CartPoleState next = plant.state();
    const double t_next = static_cast<double>(k + 1) * period;
    if (!finite_state(next, plant.has_cart())) {
      result.status = RolloutStatus::kDiverged;
      result.stopped_at = t_next;
      result.reason = "plant state became non-finite (NaN or Inf)";
      break;
    }
    if (track > 0.0 && std::abs(next.x) > track) {
      char text[128];
      std::snprintf(text, sizeof text, "cart left the track at x = %.4g m (track.half_length = %.4g m)",
                    next.x, track);
      result.status = RolloutStatus::kTrackLimit;
      result.stopped_at = t_next;
      result.reason = text;
      break;
    }
  }
  log_lumped_disturbance(config, controller, result.trajectory);
  return result;
}

}  // namespace cartpole
