#pragma once
// A Controller whose commands come from Python: an object with
// reset(obs, reference) and update(obs, reference, dt) -> float, or a
// callable f(obs, reference, dt) -> float. Called with the GIL held. An
// exception, or a result that is not a number, is kept as error() and the
// command becomes NaN, so the loop stops the run as "diverged" at that
// sample; the caller replaces the reason with error().

#include <string>

#include <pybind11/pybind11.h>

#include "cartpole/control/controller.h"

namespace cartpole::python {

class PythonController final : public Controller {
 public:
  explicit PythonController(pybind11::object target);
  [[nodiscard]] std::string_view name() const override { return "python"; }
  void reset(const Observation& first, const ReferenceSample& reference) override;
  [[nodiscard]] double update(const Observation& obs, const ReferenceSample& reference, double dt) override;
  // Empty unless the Python side failed: "<ExceptionType>: <message>".
  [[nodiscard]] const std::string& error() const { return error_; }
  // "python:<type name>" for the summary.
  [[nodiscard]] std::string label() const;

 private:
  pybind11::object target_;
  pybind11::object update_;
  pybind11::object reset_;
  std::string error_;
};

}  // namespace cartpole::python
