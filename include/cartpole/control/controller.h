#pragma once
// Controller: computes the cart force from what a real controller sees: the
// measured state, the reference and the time. It never reads the truth. A
// controller keeps its own nominal model and its own state; update() is
// called once per control period by the rollout loop, which alone knows time.
//
// Telemetry: a controller declares the internal signals it exports (name,
// unit, description) in signals(); after each update() telemetry() writes
// their values in the same order. The loop logs them as trajectory columns
// named after the signals, so the loop knows no controller.

#include <span>
#include <stdexcept>
#include <string_view>

namespace cartpole {

class NominalModel;

// The reference x_d at one instant, with its first two time derivatives.
struct ReferenceSample {
  double value = 0.0;  // x_d [rad]
  double rate = 0.0;   // x_d_dot [rad/s]
  double accel = 0.0;  // x_d_ddot [rad/s^2]
};

// The measured state at one control instant.
struct Observation {
  double t = 0.0;          // time [s]
  double x = 0.0;          // cart position [m] (NaN on plants without a cart)
  double x_dot = 0.0;      // cart velocity [m/s] (NaN on plants without a cart)
  double theta = 0.0;      // pole angle [rad]
  double theta_dot = 0.0;  // pole rate [rad/s]
};

// One exported signal.
struct SignalSpec {
  std::string_view name;         // trajectory.csv column, e.g. "sigma"
  std::string_view unit;         // e.g. "rad/s^2"
  std::string_view description;  // one line, with the paper's equation number
};

// Any exception a controller throws ends its run as "controller_error" with
// the exception's text as the reason, except this one: thrown to stop the
// whole program's work (Python's KeyboardInterrupt or SystemExit raised in a
// controller written in Python), it leaves the loop untouched.
class ControllerAbort : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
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

  // The signals telemetry() writes, in order.
  [[nodiscard]] virtual std::span<const SignalSpec> signals() const { return {}; }
  // Writes the values of signals() after the last update(); `values` has
  // signals().size() elements.
  virtual void telemetry(std::span<double> /*values*/) const {}

  // The nominal model the command is computed from, or nullptr when the
  // controller has none; the loop uses it for the lumped-disturbance column.
  [[nodiscard]] virtual const NominalModel* nominal_model() const { return nullptr; }
  // The absolute floor on |b(x)| [rad/(s^2 N)] the controller applies, 0 if none.
  [[nodiscard]] virtual double b_floor() const { return 0.0; }
  // True when the last command used the floor instead of the model's b(x).
  [[nodiscard]] virtual bool b_regularized() const { return false; }
};

}  // namespace cartpole
