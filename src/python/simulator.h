#pragma once
// Simulator: a scenario's loop opened up for stepping. Built like a run
// (validated, truth resolved, the selected plant), then stepped one control
// period at a time with a command from outside, through the same Stepper as
// run_rollout: the sensor, actuator, disturbance and track of the scenario.
//
//   reset(seed)  fresh disturbance and sensor streams (seed: disturbance.seed
//                = seed, sensor.seed = seed + 1; none: the scenario's), the
//                plant at [initial]; returns the first observation
//   step(u)      one period with u held; done when the run would stop
//                (diverged, track_limit) or at the last sample t = duration

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "cartpole/model/nominal_model.h"
#include "cartpole/plant/plant.h"
#include "cartpole/scenario/scenario.h"
#include "cartpole/sim/rollout.h"
#include "cartpole/sim/stepper.h"

namespace cartpole::python {

class Simulator {
 public:
  // Throws InputError for a scenario the CLI would refuse.
  Simulator(Scenario scenario, const std::string& origin);

  const Observation& reset(std::optional<std::uint64_t> seed);
  const Observation& step(double u_command);

  [[nodiscard]] const StepSample& sample() const { return stepper_->sample(); }
  [[nodiscard]] bool done() const { return done_; }
  [[nodiscard]] RolloutStatus status() const { return status_; }
  [[nodiscard]] const std::string& reason() const { return reason_; }
  [[nodiscard]] const NominalModel& nominal() const { return config_.nominal; }
  [[nodiscard]] const RolloutConfig& config() const { return config_; }
  [[nodiscard]] const Scenario& scenario() const { return scenario_; }
  [[nodiscard]] std::size_t periods() const { return stepper_->periods(); }

 private:
  Scenario scenario_;
  RolloutConfig config_;
  std::unique_ptr<Plant> plant_;
  std::unique_ptr<Reference> reference_;
  std::unique_ptr<Disturbance> disturbance_;
  std::unique_ptr<Stepper> stepper_;
  bool done_ = false;
  RolloutStatus status_ = RolloutStatus::kOk;
  std::string reason_;
};

}  // namespace cartpole::python
