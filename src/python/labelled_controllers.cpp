#include "labelled_controllers.h"

#include <string>
#include <utility>

#include "python_controller.h"

namespace py = pybind11;

namespace cartpole::python {

namespace {

std::vector<std::pair<std::string, py::object>> labelled(const py::object& controllers) {
  std::vector<std::pair<std::string, py::object>> out;
  if (py::isinstance<py::dict>(controllers)) {
    for (const auto& [label, value] : controllers.cast<py::dict>()) {
      out.emplace_back(py::str(label).cast<std::string>(), py::reinterpret_borrow<py::object>(value));
    }
    return out;
  }
  for (const py::handle value : controllers) {
    const std::string label = py::isinstance<py::str>(value) ? value.cast<std::string>() : python_controller_name(value);
    out.emplace_back(label, py::reinterpret_borrow<py::object>(value));
  }
  return out;
}

}  // namespace

std::vector<CompareController> labelled_controllers(const py::object& controllers, const Registry& registry) {
  std::vector<CompareController> out;
  for (const auto& [label, value] : labelled(controllers)) {
    if (py::isinstance<py::str>(value)) {
      out.emplace_back(label, registry.controllers.at(value.cast<std::string>(), "controllers").name);
    } else {
      out.emplace_back(label, python_controller_entry(python_controller_name(value), value, true));
    }
  }
  return out;
}

}  // namespace cartpole::python
