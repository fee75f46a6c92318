#include "python_controller.h"

#include <stdexcept>

namespace py = pybind11;

namespace cartpole::python {

namespace {

std::string type_name(const py::handle& h) { return py::str(py::type::of(h).attr("__name__")).cast<std::string>(); }

// The loop's exception for a Python one: PythonAbort for what stops the
// script, else a runtime_error "<where><Type>: <message>".
[[noreturn]] void rethrow(py::error_already_set& e, const std::string& where) {
  if (e.matches(PyExc_KeyboardInterrupt) || e.matches(PyExc_SystemExit)) throw PythonAbort(std::move(e));
  const std::string message = py::str(e.value()).cast<std::string>();
  const std::string type = py::str(e.type().attr("__name__")).cast<std::string>();
  throw std::runtime_error(where + (message.empty() ? type : type + ": " + message));
}

double to_force(const py::object& u) {
  const double value = PyNumber_Check(u.ptr()) ? PyFloat_AsDouble(u.ptr()) : -1.0;
  if (!PyNumber_Check(u.ptr()) || (value == -1.0 && PyErr_Occurred())) {
    PyErr_Clear();
    throw std::runtime_error("controller returned " + type_name(u) + ", not a number (the cart force in N)");
  }
  return value;
}

}  // namespace

PythonController::PythonController(py::object target, const ControllerContext& context) : target_(std::move(target)) {
  if (py::hasattr(target_, "update")) {
    update_ = target_.attr("update");
    if (py::hasattr(target_, "reset")) reset_ = target_.attr("reset");
  } else if (PyCallable_Check(target_.ptr())) {
    update_ = target_;
  } else {
    throw py::type_error("controller must be a registered name, an object with update(obs, reference, dt), "
                         "or a callable f(obs, reference, dt) -> float");
  }
  if (py::hasattr(target_, "configure")) target_.attr("configure")(context);
  if (py::hasattr(target_, "signals") && !target_.attr("signals").is_none()) {
    for (const py::handle s : target_.attr("signals")) {
      Signal signal;
      if (py::isinstance<py::str>(s)) {
        signal.name = s.cast<std::string>();
      } else {
        const py::tuple t = py::reinterpret_borrow<py::object>(s).cast<py::tuple>();
        if (t.size() != 3) throw py::type_error("signals: each item is a name or (name, unit, description)");
        signal = {t[0].cast<std::string>(), t[1].cast<std::string>(), t[2].cast<std::string>()};
      }
      if (signal.name.empty()) throw py::value_error("signals: a signal needs a name");
      signal_text_.push_back(std::move(signal));
    }
    if (!signal_text_.empty()) telemetry_ = target_.attr("telemetry");
  }
  for (const Signal& s : signal_text_) specs_.push_back({s.name, s.unit, s.description});
  if (py::hasattr(target_, "nominal_model") && !target_.attr("nominal_model").is_none()) {
    nominal_ = target_.attr("nominal_model").cast<NominalModel>();
  }
}

PythonController::~PythonController() {
  py::gil_scoped_acquire gil;
  telemetry_ = py::object();
  reset_ = py::object();
  update_ = py::object();
  target_ = py::object();
}

void PythonController::reset(const Observation& first, const ReferenceSample& reference) {
  if (!reset_) return;
  py::gil_scoped_acquire gil;
  try {
    reset_(first, reference);
  } catch (py::error_already_set& e) {
    rethrow(e, "reset raised ");
  }
}

double PythonController::update(const Observation& obs, const ReferenceSample& reference, double dt) {
  py::gil_scoped_acquire gil;
  try {
    return to_force(update_(obs, reference, dt));
  } catch (py::error_already_set& e) {
    rethrow(e, "");
  }
}

void PythonController::telemetry(std::span<double> values) const {
  if (values.empty()) return;
  py::gil_scoped_acquire gil;
  try {
    const py::sequence out = telemetry_().cast<py::sequence>();
    if (out.size() != values.size()) {
      throw std::runtime_error("telemetry() returned " + std::to_string(out.size()) + " values for " +
                               std::to_string(values.size()) + " signals");
    }
    for (std::size_t i = 0; i < values.size(); ++i) values[i] = out[i].cast<double>();
  } catch (py::error_already_set& e) {
    rethrow(e, "telemetry raised ");
  } catch (const py::cast_error& e) {
    throw std::runtime_error(std::string("telemetry() must return a sequence of floats: ") + e.what());
  }
}

std::string python_controller_name(const py::handle& target) {
  // A function is named by itself, an object by its class.
  const py::handle named = PyFunction_Check(target.ptr()) ? target : py::handle(py::type::of(target));
  return "python:" + py::str(named.attr("__name__")).cast<std::string>();
}

ControllerEntry python_controller_entry(const std::string& name, py::object target, bool copy_per_run) {
  ControllerEntry e;
  e.name = name;
  e.description = "a controller written in Python";
  // The entry, copied into registries, outlives no interpreter call safely
  // without the GIL: its object is held through a shared handle released with it.
  auto held = std::shared_ptr<py::object>(new py::object(std::move(target)), [](py::object* p) {
    py::gil_scoped_acquire gil;
    delete p;
  });
  e.make = [held, copy_per_run](const ParamSet&, const ControllerContext& context) -> std::unique_ptr<Controller> {
    py::gil_scoped_acquire gil;
    py::object target = copy_per_run ? py::module_::import("copy").attr("deepcopy")(*held) : *held;
    return std::make_unique<PythonController>(std::move(target), context);
  };
  return e;
}

}  // namespace cartpole::python
