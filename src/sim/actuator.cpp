#include "cartpole/sim/actuator.h"

#include <algorithm>
#include <cmath>

namespace cartpole {

Actuator::Actuator(const ActuatorParams& params)
    : params_(params), queue_(params.delay_periods, 0.0) {}

double Actuator::push_command(double u_command) {
  if (queue_.empty()) return u_command;
  const double due = queue_[head_];
  queue_[head_] = u_command;
  head_ = (head_ + 1) % queue_.size();
  return due;
}

double Actuator::apply(double delayed_command, double dt) {
  const double target = params_.u_max > 0.0
                            ? std::clamp(delayed_command, -params_.u_max, params_.u_max)
                            : delayed_command;
  if (params_.lag > 0.0) {
    output_ += (target - output_) * -std::expm1(-dt / params_.lag);
  } else {
    output_ = target;
  }
  return output_;
}

}  // namespace cartpole
