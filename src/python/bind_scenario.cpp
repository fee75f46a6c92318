// Scenario: load_scenario, overrides with the CLI's --set checks, to_toml, get.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "cartpole/app/builtin_registry.h"
#include "cartpole/base/errors.h"

namespace py = pybind11;

namespace cartpole::python {

namespace {

// The text --set would be given for a Python value.
std::string override_text(const py::handle& value) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::float_>(value)) return py::repr(value).cast<std::string>();
  return py::str(value).cast<std::string>();
}

py::object get_key(const PyScenario& s, const std::string& key) {
  const std::optional<KeyValue> value = key_value(s.scenario, key);
  if (!value) throw py::key_error("no scenario key " + key + " (Scenario.keys() lists them)");
  return std::visit([](const auto& v) -> py::object { return py::cast(v); }, *value);
}

}  // namespace

std::vector<std::string> override_lines(const py::object& overrides) {
  std::vector<std::string> lines;
  if (overrides.is_none()) return lines;
  for (const auto& [key, value] : overrides.cast<py::dict>()) {
    lines.push_back(py::str(key).cast<std::string>() + "=" + override_text(value));
  }
  return lines;
}

void apply_overrides(Scenario& scenario, const py::object& overrides) {
  for (const std::string& line : override_lines(overrides)) apply_override(scenario, line);
}

std::string fspath(const py::handle& path) {
  return path.is_none() ? std::string() : py::module_::import("os").attr("fspath")(path).cast<std::string>();
}

PyScenario as_scenario(const py::handle& scenario) {
  if (py::isinstance<PyScenario>(scenario)) return scenario.cast<PyScenario>();
  if (py::isinstance<py::str>(scenario) || py::hasattr(scenario, "__fspath__")) {
    const std::string path = fspath(scenario);
    return PyScenario{load_builtin_scenario(path), path};
  }
  throw py::type_error("scenario must be a Scenario or a scenario file's path, got " +
                       py::str(py::type::of(scenario).attr("__name__")).cast<std::string>());
}

void bind_scenario(py::module_& m) {
  py::class_<PyScenario>(m, "Scenario", "A scenario: every key of every table, as the CLI resolves it.")
      .def(py::init([]() { return PyScenario{default_scenario(), "scenario"}; }), "The defaults.")
      .def("to_toml", [](const PyScenario& s) { return to_toml(s.scenario); },
           "The scenario as TOML with every key (what a run writes as scenario.toml).")
      .def("get", &get_key, py::arg("key"),
           "The value of a dotted key, e.g. get('sim.duration'); KeyError for an unknown key.")
      .def("keys",
           [](const PyScenario& s) {
             std::vector<std::string> keys;
             for (const KeyInfo& info : describe_keys(s.scenario)) keys.push_back(info.key);
             return keys;
           },
           "Every dotted key, in schema order.")
      .def("with_overrides",
           [](const PyScenario& s, const py::object& overrides) {
             PyScenario copy = s;
             apply_overrides(copy.scenario, overrides);
             return copy;
           },
           py::arg("overrides"),
           "A copy with {key: value} applied as --set KEY=VALUE; ValueError with the CLI's message.")
      .def_property_readonly("origin", [](const PyScenario& s) { return s.origin; },
                             "The file the scenario came from (names it in messages).")
      .def_property_readonly("controller", [](const PyScenario& s) { return s.scenario.controller.name; })
      .def_property_readonly("plant", [](const PyScenario& s) { return s.scenario.plant.name; })
      .def("__repr__", [](const PyScenario& s) {
        return "Scenario(" + s.origin + ", controller=" + s.scenario.controller.name +
               ", plant=" + s.scenario.plant.name + ")";
      });

  m.def("load_scenario",
        [](const py::object& path, const py::object& overrides) {
          PyScenario s = as_scenario(path);
          apply_overrides(s.scenario, overrides);
          return s;
        },
        py::arg("path"), py::arg("overrides") = py::none(),
        "Reads a scenario file and applies {dotted key: value} overrides as --set does.\n"
        "Raises ValueError (InputError) with the line the CLI prints after 'error: '.");
}

}  // namespace cartpole::python
