#pragma once
// Actuator between the controller's command and the cart (all off by default):
//   delay:      the command of period k acts in period k + delay_periods
//               (zero before the first one arrives)
//   saturation: target = clamp(u_delayed, -u_max, u_max)       (u_max = 0: off)
//   lag:        tau_a u_dot = target - u, integrated exactly over each physics
//               step: u += (target - u)(1 - e^{-dt/tau_a})      (tau_a = 0: off)

#include <cstdint>
#include <vector>

namespace cartpole {

struct ActuatorParams {
  double u_max = 0.0;             // saturation [N]; 0 = none
  double lag = 0.0;               // first-order time constant tau_a [s]; 0 = none
  std::uint64_t delay_periods = 0;  // control delay in control periods
};

class Actuator {
 public:
  explicit Actuator(const ActuatorParams& params);
  // Queues the command of the current period; returns the one that acts now.
  [[nodiscard]] double push_command(double u_command);
  // The force over the next physics step of dt [s] toward `delayed_command`.
  [[nodiscard]] double apply(double delayed_command, double dt);

 private:
  ActuatorParams params_;
  std::vector<double> queue_;  // ring buffer of delay_periods commands
  std::size_t head_ = 0;
  double output_ = 0.0;  // current force with lag [N]
};

}  // namespace cartpole
