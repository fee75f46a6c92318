#pragma once
// A Controller whose commands come from Python: an object with
// update(obs, reference, dt) -> float (and optionally reset(obs, reference)),
// or a callable f(obs, reference, dt) -> float. The object may also have
//   configure(context)  called once, before the run, with the scenario's
//                       ControllerContext (nominal model, control period,
//                       constraints);
//   signals             names of the telemetry it exports (a list of str, or
//                       of (name, unit, description) tuples), written as
//                       trajectory.csv columns; telemetry() -> a sequence of
//                       as many floats, called after each update;
//   nominal_model       a NominalModel: the lumped-Delta column is measured
//                       against it (else against the scenario's [nominal]).
// Called with the GIL taken for each call. An exception in it, or a result
// that is not a number, is thrown as std::runtime_error (the loop ends the
// run as "controller_error" with its text); KeyboardInterrupt and SystemExit
// are thrown as PythonAbort, which leaves the loop and is raised again in
// Python as it was.

#include <memory>
#include <string>
#include <vector>

#include <pybind11/pybind11.h>

#include "cartpole/control/controller.h"
#include "cartpole/control/controller_entry.h"
#include "cartpole/model/nominal_model.h"

namespace cartpole::python {

// KeyboardInterrupt or SystemExit raised in a Python controller, on its way
// back to Python (module.cpp translates it into the original exception).
class PythonAbort final : public ControllerAbort {
 public:
  explicit PythonAbort(pybind11::error_already_set error)
      : ControllerAbort(error.what()), error_(std::move(error)) {}
  [[nodiscard]] const pybind11::error_already_set& error() const { return error_; }

 private:
  pybind11::error_already_set error_;
};

class PythonController final : public Controller {
 public:
  // Call with the GIL held. TypeError when `target` is not a controller or
  // its signals are not a list of names.
  PythonController(pybind11::object target, const ControllerContext& context);
  // Releases the Python objects with the GIL taken (it may run on a thread of the loop's).
  ~PythonController() override;
  PythonController(const PythonController&) = delete;
  PythonController& operator=(const PythonController&) = delete;

  [[nodiscard]] std::string_view name() const override { return "python"; }
  void reset(const Observation& first, const ReferenceSample& reference) override;
  [[nodiscard]] double update(const Observation& obs, const ReferenceSample& reference, double dt) override;
  [[nodiscard]] std::span<const SignalSpec> signals() const override { return specs_; }
  void telemetry(std::span<double> values) const override;
  [[nodiscard]] const NominalModel* nominal_model() const override { return nominal_ ? &*nominal_ : nullptr; }

 private:
  struct Signal {
    std::string name, unit, description;
  };
  pybind11::object target_;
  pybind11::object update_;
  pybind11::object reset_;
  pybind11::object telemetry_;
  std::vector<Signal> signal_text_;
  std::vector<SignalSpec> specs_;  // views of signal_text_
  std::optional<NominalModel> nominal_;
};

// "python:<type name of target>".
[[nodiscard]] std::string python_controller_name(const pybind11::handle& target);
// A registry entry named `name` whose factory builds a PythonController of
// `target` itself (copy_per_run false: one run at a time) or of a
// copy.deepcopy of it for each run (runs may overlap: compare, sweep).
[[nodiscard]] ControllerEntry python_controller_entry(const std::string& name, pybind11::object target,
                                                      bool copy_per_run);

}  // namespace cartpole::python
