#include "cartpole/sim/disturbance.h"

#include <cmath>

namespace cartpole {

double uniform01(std::mt19937_64& engine) {
  return static_cast<double>(engine() >> 11) * 0x1.0p-53;
}

Disturbance::Disturbance(const DisturbanceParams& params)
    : params_(params), engine_(params.seed) {}

void Disturbance::begin_control_period() {
  if (params_.kind == DisturbanceKind::kPaper) held_sample_ = uniform01(engine_);
}

double Disturbance::evaluate(double theta, double theta_dot, double t) const {
  switch (params_.kind) {
    case DisturbanceKind::kPaper:  // (33)
      return 0.01 * std::sin(10.0 * theta) + 0.05 * std::cos(theta_dot) + 0.25 * std::sin(t) +
             params_.rand_scale * held_sample_;
    case DisturbanceKind::kZero:
      return 0.0;
    case DisturbanceKind::kConstant:
      return params_.value;
    case DisturbanceKind::kSine:
      return params_.amplitude * std::sin(params_.omega * t);
  }
  return 0.0;
}

}  // namespace cartpole
