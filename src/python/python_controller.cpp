#include "python_controller.h"

#include <limits>

namespace py = pybind11;

namespace cartpole::python {

namespace {

std::string describe(py::error_already_set& e) {
  const std::string type = py::str(e.type().attr("__name__")).cast<std::string>();
  const std::string message = py::str(e.value()).cast<std::string>();
  return message.empty() ? type : type + ": " + message;
}

}  // namespace

PythonController::PythonController(py::object target) : target_(std::move(target)) {
  if (py::hasattr(target_, "update")) {
    update_ = target_.attr("update");
    if (py::hasattr(target_, "reset")) reset_ = target_.attr("reset");
  } else if (PyCallable_Check(target_.ptr())) {
    update_ = target_;
  } else {
    throw py::type_error("controller must be a registered name, an object with update(obs, reference, dt), "
                         "or a callable f(obs, reference, dt) -> float");
  }
}

std::string PythonController::label() const {
  return "python:" + py::str(py::type::of(target_).attr("__name__")).cast<std::string>();
}

void PythonController::reset(const Observation& first, const ReferenceSample& reference) {
  error_.clear();
  if (!reset_) return;
  py::gil_scoped_acquire gil;
  try {
    reset_(first, reference);
  } catch (py::error_already_set& e) {
    error_ = "reset raised " + describe(e);
  }
}

double PythonController::update(const Observation& obs, const ReferenceSample& reference, double dt) {
  constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
  if (!error_.empty()) return kNan;
  py::gil_scoped_acquire gil;
  py::object u;
  try {
    u = update_(obs, reference, dt);
  } catch (py::error_already_set& e) {
    error_ = describe(e);
    return kNan;
  }
  if (!PyFloat_Check(u.ptr()) && !PyLong_Check(u.ptr()) && !PyNumber_Check(u.ptr())) {
    error_ = "controller returned " + py::str(py::type::of(u).attr("__name__")).cast<std::string>() +
             ", not a number (the cart force in N)";
    return kNan;
  }
  const double value = PyFloat_AsDouble(u.ptr());
  if (value == -1.0 && PyErr_Occurred()) {
    PyErr_Clear();
    error_ = "controller returned " + py::str(py::type::of(u).attr("__name__")).cast<std::string>() +
             ", not a number (the cart force in N)";
    return kNan;
  }
  return value;
}

}  // namespace cartpole::python
