#pragma once
// The parts of the cartpole_smc module, one bind function per file.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "cartpole/app/run_scenario.h"
#include "cartpole/scenario/scenario.h"

namespace cartpole::python {

// A scenario and the name its messages use (the file it came from), as
// validate_scenario reports it in the CLI.
struct PyScenario {
  Scenario scenario;
  std::string origin;
};

// One finished rollout, as run() returns it.
struct PyResult {
  RunOutcome outcome;
  std::string origin;
  // Where the rows streamed (run(..., out=DIR)): then outcome's trajectory
  // is empty and DIR/trajectory.csv holds them. Empty: rows in memory.
  std::string dir;

  // The rows: in memory, or read from dir.
  [[nodiscard]] Trajectory trajectory() const;
};

// A Scenario, or a scenario file's path (str or os.PathLike), loaded as
// load_scenario does; TypeError for anything else.
[[nodiscard]] PyScenario as_scenario(const pybind11::handle& scenario);

// Selects `controller` in `scenario`: a registered name (str), or a Python
// controller (python_controller.h), added to a copy of the scenario's
// registry as "python:<Class>" and run on the object itself.
void select_controller(Scenario& scenario, const pybind11::handle& controller);
// A path (str or os.PathLike) as os.fspath gives it; None: "" (the default).
[[nodiscard]] std::string fspath(const pybind11::handle& path);
// A JSON document as Python objects (dict, list, float, int, str, bool, None).
[[nodiscard]] pybind11::object to_python(const nlohmann::ordered_json& j);

// A dict of dotted keys as --set's KEY=VALUE texts, in order (None: none).
[[nodiscard]] std::vector<std::string> override_lines(const pybind11::object& overrides);
// Applies a dict of dotted keys through apply_override, as --set does.
void apply_overrides(Scenario& scenario, const pybind11::object& overrides);
// [x, x_dot, theta, theta_dot] as a float64 array of 4 (states, observations).
pybind11::array_t<double> state_array(double x, double x_dot, double theta, double theta_dot);

void bind_types(pybind11::module_& m);      // Observation, ReferenceSample, state, nominal model
void bind_scenario(pybind11::module_& m);   // Scenario, load_scenario
void bind_run(pybind11::module_& m);        // run, Result, make_controller
void bind_compare(pybind11::module_& m);    // compare
void bind_audit(pybind11::module_& m);      // audit
void bind_sweep(pybind11::module_& m);      // sweep
void bind_simulator(pybind11::module_& m);  // Simulator
void bind_renderer(pybind11::module_& m);   // Renderer, render_frames, render_video

}  // namespace cartpole::python
