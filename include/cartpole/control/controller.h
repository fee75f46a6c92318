#pragma once
// Controller: computes the cart force from what a real controller sees: the
// measured state, the reference and the time. It never reads the truth. A
// controller keeps its own nominal model and its own state; update() is
// called once per control period by the rollout loop, which alone knows time.

#include <limits>
#include <string_view>

#include "cartpole/sim/reference.h"

namespace cartpole {

// The measured state at one control instant.
struct Observation {
  double t = 0.0;          // time [s]
  double x = 0.0;          // cart position [m] (NaN on plants without a cart)
  double x_dot = 0.0;      // cart velocity [m/s]
  double theta = 0.0;      // pole angle [rad]
  double theta_dot = 0.0;  // pole rate [rad/s]
};

// Internal signals exposed for logging; NaN where a controller has none.
struct ControllerTelemetry {
  static constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
  double s = kNone;          // sliding surface, (3) or (17)
  double sigma = kNone;      // sliding manifold, (5) or (19)
  double rho_hat = kNone;    // adaptive gain used in this command, (9) or (25)
  double delta_hat = kNone;  // disturbance estimate, (16) [rad/s^2]
  bool b_regularized = false;  // |b(x)| was below the floor and was raised to it
};

class Controller {
 public:
  virtual ~Controller() = default;
  [[nodiscard]] virtual std::string_view name() const = 0;
  // Clears all internal state; `first` and `reference` are the first sample.
  virtual void reset(const Observation& first, const ReferenceSample& reference) = 0;
  // Returns the cart force [N] for the period starting at obs.t; dt [s] > 0 is
  // the control period.
  [[nodiscard]] virtual double update(const Observation& obs, const ReferenceSample& reference,
                                      double dt) = 0;
  [[nodiscard]] virtual ControllerTelemetry telemetry() const { return {}; }
};

}  // namespace cartpole
