#pragma once
// Low-pass disturbance observer of eq. (16), in derivative-free form.
//
//   Delta_hat = 1/(tau p + 1) (x2_dot - f - b u)                         (16)
//
// Written with an internal state z,
//   z_dot = f + b u + Delta_hat,     Delta_hat = (x2 - z) / tau,
// gives tau Delta_hat_dot = x2_dot - f - b u - Delta_hat, which is (16),
// without differentiating the measured x2. Discretised with forward Euler at
// the control period T (stable for T < 2 tau).
// In: measured x2 = theta_dot, and after the command is chosen, f + b u.
// Out: Delta_hat [rad/s^2].

namespace cartpole {

class DisturbanceObserver {
 public:
  explicit DisturbanceObserver(double tau) : tau_(tau) {}
  // z(0) = x2(0): Delta_hat(0) = 0.
  void reset(double x2) { z_ = x2; }
  // Delta_hat for the current measurement x2 [rad/s].
  [[nodiscard]] double estimate(double x2) const { return (x2 - z_) / tau_; }
  // Advances z over one period T [s] with the model acceleration f + b u
  // [rad/s^2] applied in it and the current estimate.
  void advance(double model_accel, double delta_hat, double period) {
    z_ += period * (model_accel + delta_hat);
  }

 private:
  double tau_;     // filter time constant [s]
  double z_ = 0.0; // filtered model of x2 [rad/s]
};

}  // namespace cartpole
