#pragma once
// Measurement model between the truth and the controller (all off by default):
//   theta_meas     = Q(theta + n_theta),   n_theta ~ N(0, theta_noise^2)
//   theta_dot_meas = theta_dot + n_rate,   n_rate  ~ N(0, theta_dot_noise^2)
//   Q(v) = theta_resolution * round(v / theta_resolution)   (encoder; 0 = off;
//          v itself when |v| / theta_resolution >= 2^52: a step below v's precision)
// Noise is drawn once per control period from its own seeded mt19937_64
// stream (Box-Muller on 53-bit uniforms), so it is reproducible on any
// standard library and independent of the disturbance's stream.

#include <cstdint>
#include <random>

#include "cartpole/control/controller.h"
#include "cartpole/model/exact_model.h"

namespace cartpole {

struct SensorParams {
  double theta_noise = 0.0;       // standard deviation [rad]
  double theta_dot_noise = 0.0;   // standard deviation [rad/s]
  double theta_resolution = 0.0;  // encoder step [rad]; 0 = continuous
  std::uint64_t seed = 1;         // noise stream seed
};

// A standard normal sample from two uniforms (Box-Muller, cosine branch).
[[nodiscard]] double standard_normal(std::mt19937_64& engine);

class Sensor {
 public:
  explicit Sensor(const SensorParams& params);
  // The controller's view of `truth` at time t [s].
  [[nodiscard]] Observation measure(double t, const CartPoleState& truth);

 private:
  SensorParams params_;
  std::mt19937_64 engine_;
};

}  // namespace cartpole
