#include "simulator.h"

#include <stdexcept>

#include "cartpole/app/plants.h"
#include "cartpole/app/run_scenario.h"

namespace cartpole::python {

Simulator::Simulator(Scenario scenario, const std::string& origin) {
  const RunPlan plan = compile(scenario, origin);
  scenario_ = plan.scenario;
  config_ = plan.rollout;
  plant_ = make_plant(plan);
  reference_ = scenario_.reference_entry().make(scenario_.selected_reference_params());
  reset(std::nullopt);
}

const Observation& Simulator::reset(std::optional<std::uint64_t> seed) {
  if (seed) {
    scenario_.disturbance_seed = *seed;
    scenario_.sensor.seed = *seed + 1;
    config_.sensor.seed = scenario_.sensor.seed;
  }
  stepper_.reset();
  disturbance_ = scenario_.disturbance_entry().make(scenario_.selected_disturbance_params(), scenario_.disturbance_seed);
  stepper_ = std::make_unique<Stepper>(config_, *plant_, *reference_, *disturbance_);
  done_ = false;
  status_ = RolloutStatus::kOk;
  reason_.clear();
  return stepper_->sample().obs;
}

const Observation& Simulator::step(double u) {
  if (done_) throw std::logic_error("the episode is done (" + std::string(to_string(status_)) + "): call reset()");
  if (const StepCheck command = stepper_->check_command(u); command.stops()) {
    done_ = true;
    status_ = command.status;
    reason_ = command.reason;
    return stepper_->sample().obs;
  }
  (void)stepper_->apply(u);
  const StepCheck check = stepper_->advance();
  if (check.stops()) {
    done_ = true;
    status_ = check.status;
    reason_ = check.reason;
  } else if (stepper_->at_last_sample()) {
    done_ = true;
  }
  return stepper_->sample().obs;
}

}  // namespace cartpole::python
