#pragma once
// Plant: the "true" dynamics a rollout drives. The rollout loop holds the
// input constant over one physics step of dt seconds (zero-order hold) and
// knows nothing else about the plant, so analytic and Bullet plants are
// interchangeable.

#include <cstddef>
#include <span>
#include <string_view>

#include "cartpole/model/exact_model.h"

namespace cartpole {

// Input held over one physics step.
struct PlantInput {
  double cart_force = 0.0;         // force on the cart along +x [N]
  double pole_disturbance = 0.0;   // added to theta_ddot exactly, eq. (33) [rad/s^2]
};

// Impacts at the ends of the track (bumpers), since the last reset.
struct ImpactLog {
  std::size_t count = 0;
  double max_speed = 0.0;  // largest cart speed into a stop [m/s]
};

class Plant {
 public:
  virtual ~Plant() = default;

  // The plant's registered name, e.g. "bullet".
  [[nodiscard]] virtual std::string_view name() const = 0;
  // False when the plant has no cart coordinates (the paper's 2-state
  // model); x and x_dot of state() are then NaN.
  [[nodiscard]] virtual bool has_cart() const = 0;
  virtual void reset(const CartPoleState& initial) = 0;
  // Advances the state by dt [s] > 0 with `input` held constant.
  virtual void step(const PlantInput& input, double dt) = 0;
  [[nodiscard]] virtual CartPoleState state() const = 0;
  // The true input gain d(theta_ddot)/dF at angle theta [rad/(s^2 N)], for
  // turning a disturbance into a matched cart force.
  [[nodiscard]] virtual double input_gain(double theta) const = 0;
  // True when the plant models the track's ends itself (physical end stops):
  // the loop then lets the run go on at the track's half-length.
  [[nodiscard]] virtual bool has_end_stops() const { return false; }
  [[nodiscard]] virtual ImpactLog impacts() const { return {}; }
  // The pole's shape beyond theta: the relative angles of a flexible pole's
  // bending joints, pivot outwards (docs/truth.md, Flexible pole), logged
  // as the trajectory columns bend_1 ... after the controller's signals so
  // a video can draw the pole bent. 0 joints for a rigid pole.
  [[nodiscard]] virtual std::size_t bending_joints() const { return 0; }
  // Writes bending_joints() angles [rad] of the current state.
  virtual void bending(std::span<double> /*angles*/) const {}
};

}  // namespace cartpole
