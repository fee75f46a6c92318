#include "cartpole/sim/sensor.h"

#include <cmath>
#include <numbers>

#include "cartpole/sim/disturbance.h"

namespace cartpole {

double standard_normal(std::mt19937_64& engine) {
  const double u1 = 1.0 - uniform01(engine);  // (0, 1]: log is finite
  const double u2 = uniform01(engine);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

Sensor::Sensor(const SensorParams& params) : params_(params), engine_(params.seed) {}

Observation Sensor::measure(double t, const CartPoleState& truth) {
  Observation obs{t, truth.x, truth.x_dot, truth.theta, truth.theta_dot};
  if (params_.theta_noise > 0.0) obs.theta += params_.theta_noise * standard_normal(engine_);
  if (params_.theta_dot_noise > 0.0) {
    obs.theta_dot += params_.theta_dot_noise * standard_normal(engine_);
  }
  if (params_.theta_resolution > 0.0) {
    // At 2^52 steps or more (or when v / step overflows, step = 5e-324) the
    // step is below the angle's own precision: Q(v) is v to within half a step.
    const double steps = obs.theta / params_.theta_resolution;
    if (std::abs(steps) < 0x1p52) obs.theta = params_.theta_resolution * std::round(steps);
  }
  return obs;
}

}  // namespace cartpole
