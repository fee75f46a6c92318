#include "cartpole/sim/stepper.h"

#include <cmath>
#include <cstdio>

#include "cartpole/control/sliding_math.h"

namespace cartpole {

namespace {

bool finite_state(const CartPoleState& s, bool has_cart) {
  const bool pole = std::isfinite(s.theta) && std::isfinite(s.theta_dot);
  return has_cart ? pole && std::isfinite(s.x) && std::isfinite(s.x_dot) : pole;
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

}  // namespace

Stepper::Stepper(const RolloutConfig& config, Plant& plant, const Reference& reference, Disturbance& disturbance,
                 const std::atomic<bool>* stop, std::size_t interrupt_at)
    : config_(config),
      plant_(plant),
      reference_(reference),
      disturbance_(disturbance),
      stop_(stop),
      interrupt_at_(interrupt_at),
      periods_(static_cast<std::size_t>(std::llround(config.duration / config.control_period))),
      substeps_(static_cast<std::size_t>(std::llround(config.control_period / config.dt))),
      gain_floor_(0.02 * std::abs(plant.input_gain(0.0))),
      track_(plant.has_cart() && !plant.has_end_stops() ? config.track_half_length : 0.0),
      sensor_(config.sensor),
      actuator_(config.actuator) {
  plant_.reset(config_.initial);
  measure();
}

void Stepper::measure() {
  sample_.t = static_cast<double>(sample_.k) * config_.control_period;
  sample_.state = plant_.state();
  sample_.obs = sensor_.measure(sample_.t, sample_.state);
  sample_.ref = reference_.evaluate(sample_.t);
}

double Stepper::delta_at_sample() const {
  return disturbance_.evaluate(sample_.state.theta, sample_.state.theta_dot, sample_.t);
}

StepCheck Stepper::check_stop() const {
  StepCheck check;
  check.t = sample_.t;
  if (sample_.k >= interrupt_at_ || (stop_ != nullptr && stop_->load(std::memory_order_relaxed))) {
    check.status = RolloutStatus::kInterrupted;
    check.reason = "interrupted by a signal";
  }
  return check;
}

StepCheck Stepper::check_command(double u) const {
  StepCheck check;
  check.t = sample_.t;
  if (std::isfinite(u) && std::abs(u) <= config_.max_abs_u) return check;
  char text[160];
  if (std::isfinite(u)) {
    std::snprintf(text, sizeof text, "|u| = %.6g N exceeds sim.max_abs_u = %.6g N", std::abs(u), config_.max_abs_u);
  } else {
    std::snprintf(text, sizeof text, "controller output u is %s", std::isnan(u) ? "NaN" : "infinite");
  }
  check.status = RolloutStatus::kDiverged;
  check.reason = text;
  return check;
}

PeriodRecord Stepper::apply(double u_command) {
  const bool last = at_last_sample();
  const double t = sample_.t;
  const double dt = config_.dt;
  const CartPoleState& state = sample_.state;
  if (!last) disturbance_.begin_control_period();
  const double delayed = actuator_.push_command(u_command);
  PeriodRecord record;
  record.delta = disturbance_.evaluate(state.theta, state.theta_dot, t);
  // Physics of period k. The row logs the force and Delta of its first substep.
  for (std::size_t j = 0; j < substeps_ && !last; ++j) {
    const double force = actuator_.apply(delayed, dt);
    const CartPoleState s = j == 0 ? state : plant_.state();
    const double d = j == 0 ? record.delta
                            : disturbance_.evaluate(s.theta, s.theta_dot, t + static_cast<double>(j) * dt);
    if (j == 0) record.applied = force;
    plant_.step(disturbed_input(config_.channel, plant_, force, d, s.theta, gain_floor_), dt);
  }
  if (last) record.applied = actuator_.apply(delayed, 0.0);  // the force at t_N, no time passes
  return record;
}

StepCheck Stepper::advance() {
  const CartPoleState next = plant_.state();
  StepCheck check;
  check.t = static_cast<double>(sample_.k + 1) * config_.control_period;
  if (!finite_state(next, plant_.has_cart())) {
    check.status = RolloutStatus::kDiverged;
    check.reason = "plant state became non-finite (NaN or Inf)";
    return check;
  }
  if (track_ > 0.0 && std::abs(next.x) > track_) {
    char text[128];
    std::snprintf(text, sizeof text, "cart left the track at x = %.4g m (track.half_length = %.4g m)",
                  next.x, track_);
    check.status = RolloutStatus::kTrackLimit;
    check.reason = text;
    return check;
  }
  ++sample_.k;
  measure();
  return check;
}

}  // namespace cartpole
