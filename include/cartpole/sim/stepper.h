#pragma once
// Stepper: the body of the rollout loop, one control period at a time, with
// the command supplied from outside. run_rollout drives it with a
// Controller; the Python Simulator drives it by hand. Both go through the
// same code, so stepping by hand with a controller's commands reproduces a
// run bit for bit.
//
//   sample()         t_k, the true state, the sensor's observation, x_d(t_k)
//   check_stop()     the stop token, polled at each sample: "interrupted"
//   check_command(u) u finite and |u| <= sim.max_abs_u, else "diverged"
//   apply(u)         the physics of period k with command u held (none at
//                    the last sample k = N); returns the row's force and Delta
//   advance()        k -> k + 1: checks the new state (finite, else
//                    "diverged"; on the track, else "track_limit") and,
//                    when it is fine, measures the next sample
// Every reason a run stops is decided here, with its one message.

#include <atomic>
#include <cstddef>
#include <limits>
#include <string>

#include "cartpole/control/controller.h"
#include "cartpole/model/exact_model.h"
#include "cartpole/plant/plant.h"
#include "cartpole/sim/actuator.h"
#include "cartpole/sim/disturbance.h"
#include "cartpole/sim/reference.h"
#include "cartpole/sim/rollout.h"
#include "cartpole/sim/sensor.h"

namespace cartpole {

// What the controller sees at the start of period k, and the truth.
struct StepSample {
  std::size_t k = 0;
  double t = 0.0;  // [s]
  CartPoleState state;
  Observation obs;
  ReferenceSample ref;
};

// The force and Delta a period's row logs: those of its first substep.
struct PeriodRecord {
  double applied = 0.0;  // actuator output [N]
  double delta = 0.0;    // disturbance at the sample [rad/s^2]
};

// Why the loop stops, if it does.
struct StepCheck {
  RolloutStatus status = RolloutStatus::kOk;
  double t = 0.0;      // time it stops at [s]: the sample's, or the new sample's for advance()
  std::string reason;  // empty when ok
  [[nodiscard]] bool stops() const { return status != RolloutStatus::kOk; }
};

class Stepper {
 public:
  // None is owned and all must outlive the stepper; the disturbance must be
  // fresh; `stop` may be null (never stops); at sample `interrupt_at` it
  // stops as if `stop` were set (RolloutOptions::interrupt_at_period).
  // Resets the plant to config.initial and measures sample 0.
  Stepper(const RolloutConfig& config, Plant& plant, const Reference& reference, Disturbance& disturbance,
          const std::atomic<bool>* stop = nullptr,
          std::size_t interrupt_at = std::numeric_limits<std::size_t>::max());

  [[nodiscard]] const StepSample& sample() const { return sample_; }
  // N: the number of periods; the last sample is k = N.
  [[nodiscard]] std::size_t periods() const { return periods_; }
  [[nodiscard]] bool at_last_sample() const { return sample_.k == periods_; }
  // Delta at the current sample without starting a period (for the row of
  // a command the loop refuses).
  [[nodiscard]] double delta_at_sample() const;
  // Before the current sample's command: stops when the stop token is set.
  [[nodiscard]] StepCheck check_stop() const;
  // The current sample's command: stops when it is not finite or exceeds
  // sim.max_abs_u (no force is applied then).
  [[nodiscard]] StepCheck check_command(double u_command) const;
  // The physics of the current period with `u_command` (call once per sample).
  PeriodRecord apply(double u_command);
  // Moves to sample k + 1 (not at the last sample, after apply()).
  StepCheck advance();

 private:
  void measure();

  RolloutConfig config_;
  Plant& plant_;
  const Reference& reference_;
  Disturbance& disturbance_;
  const std::atomic<bool>* stop_;
  std::size_t interrupt_at_;
  std::size_t periods_;
  std::size_t substeps_;
  double gain_floor_;
  double track_;
  Sensor sensor_;
  Actuator actuator_;
  StepSample sample_;
};

}  // namespace cartpole
