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
#include "cartpole/sim/stepper.h"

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

std::string describe_u(double u, double bound) {
  char text[160];
  if (std::isfinite(u)) {
    std::snprintf(text, sizeof text, "|u| = %.6g N exceeds sim.max_abs_u = %.6g N", std::abs(u), bound);
  } else {
    std::snprintf(text, sizeof text, "controller output u is %s", std::isnan(u) ? "NaN" : "infinite");
  }
  return text;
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
  RolloutResult result{Trajectory(signal_names(controller))};
  std::vector<double> telemetry(controller.signals().size());
  Stepper stepper(config, plant, reference, disturbance);
  result.trajectory.reserve(stepper.periods() + 1);

  for (;;) {
    const StepSample& sample = stepper.sample();
    const double t = sample.t;
    if (options.stop != nullptr && options.stop->load(std::memory_order_relaxed)) {
      result.status = RolloutStatus::kInterrupted;
      result.stopped_at = t;
      result.reason = "interrupted by a signal";
      break;
    }
    const CartPoleState& state = sample.state;
    if (sample.k == 0) controller.reset(sample.obs, sample.ref);
    const double u_command = controller.update(sample.obs, sample.ref, period);
    controller.telemetry(telemetry);
    const bool regularized = controller.b_regularized();

    if (!std::isfinite(u_command) || std::abs(u_command) > config.max_abs_u) {
      // The failing sample is logged with its state and command; no force
      // was applied (u empty), so nothing after it is simulated.
      result.status = RolloutStatus::kDiverged;
      result.stopped_at = t;
      result.reason = describe_u(u_command, config.max_abs_u);
      log_row(result.trajectory, t, state, sample.obs, sample.ref, std::numeric_limits<double>::quiet_NaN(),
              u_command, stepper.delta_at_sample(), regularized, telemetry);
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
    const PeriodRecord record = stepper.apply(u_command);
    log_row(result.trajectory, t, state, sample.obs, sample.ref, record.applied, u_command, record.delta,
            regularized, telemetry);
    if (stepper.at_last_sample()) break;

    const StepCheck check = stepper.advance();
    if (check.status != RolloutStatus::kOk) {
      result.status = check.status;
      result.stopped_at = check.t;
      result.reason = check.reason;
      break;
    }
  }
  log_lumped_disturbance(config, controller, result.trajectory);
  return result;
}

}  // namespace cartpole
