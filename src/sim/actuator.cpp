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

namespace {
double target_force(const ActuatorParams& p, double command) {
  return p.gain * (p.u_max > 0.0 ? std::clamp(command, -p.u_max, p.u_max) : command);
}
}  // namespace

void Actuator::settle(double command) { output_ = target_force(params_, command); }

double Actuator::apply(double delayed_command, double dt) {
  const double target = target_force(params_, delayed_command);
  if (params_.lag > 0.0) {
    output_ += (target - output_) * -std::expm1(-dt / params_.lag);
  } else {
    output_ = target;
  }
  return output_;
}

}  // namespace cartpole
