#pragma once
// Actuator between the controller's command and the cart (all off by default):
//   delay:      the command of period k acts in period k + delay_periods
//               (zero before the first one arrives)
//   saturation: target = gain * clamp(u_delayed, -u_max, u_max)  (u_max = 0: off)
//   gain:       the force per unit of command (1 = the command is the force);
//               a rig's true gain over its nominal one (docs/recordings.md)
//   lag:        tau_a u_dot = target - u, integrated exactly over each physics
//               step: u += (target - u)(1 - e^{-dt/tau_a})      (tau_a = 0: off)

#include <cstdint>
#include <vector>

namespace cartpole {

struct ActuatorParams {
  double u_max = 0.0;             // saturation of the command [N]; 0 = none
  double gain = 1.0;              // force per unit of command [N/N]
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
  // Sets the lag's state to the force `command` holds at steady state, as
  // if it had been applied for ever (a prediction starting mid-recording).
  void settle(double command);

 private:
  ActuatorParams params_;
  std::vector<double> queue_;  // ring buffer of delay_periods commands
  std::size_t head_ = 0;
  double output_ = 0.0;  // current force with lag [N]
};

}  // namespace cartpole
