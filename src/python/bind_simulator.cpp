// Simulator: stepping by hand.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "simulator.h"

namespace py = pybind11;

namespace cartpole::python {

namespace {

// One period for CartPoleEnv in one call (each attribute read from Python
// costs a call): (observation array, true state array, t, reference, done,
// status).
py::tuple step_arrays(Simulator& sim, double u) {
  const Observation& o = sim.step(u);
  const StepSample& s = sim.sample();
  return py::make_tuple(state_array(o.x, o.x_dot, o.theta, o.theta_dot),
                        state_array(s.state.x, s.state.x_dot, s.state.theta, s.state.theta_dot), s.t, s.ref.value, sim.done(),
                        py::str(std::string(to_string(sim.status()))));
}

}  // namespace

void bind_simulator(py::module_& m) {
  py::class_<Simulator>(m, "Simulator",
                        "The scenario's loop opened up for stepping: one control period per step(u),\n"
                        "with the scenario's sensor, actuator, disturbance and track, through the same\n"
                        "code as run(). done when the run would stop, or at the last sample t = duration.")
      .def(py::init([](const py::object& scenario_or_path, const py::object& plant) {
             const PyScenario s = as_scenario(scenario_or_path);
             Scenario scenario = s.scenario;
             if (!plant.is_none()) scenario.select_plant(plant.cast<std::string>());
             return std::make_unique<Simulator>(std::move(scenario), s.origin);
           }),
           py::arg("scenario"), py::arg("plant") = py::none())
      .def("reset", &Simulator::reset, py::arg("seed") = py::none(),
           "Starts the episode again at [initial]; seed sets disturbance.seed = seed and sensor.seed = seed + 1\n"
           "(None keeps the scenario's). Returns the first Observation.")
      .def("step", &Simulator::step, py::arg("u"),
           "Holds the command u [N] over one control period; returns the next Observation.\n"
           "A u that is not finite or exceeds sim.max_abs_u ends the episode as 'diverged'.")
      .def("step_arrays", &step_arrays, py::arg("u"),
           "step(u) for CartPoleEnv, in one call: (observation [x, x_dot, theta, theta_dot] float64,\n"
           "true state as the same array, t, reference value, done, status).")
      .def_property_readonly("observation", [](const Simulator& s) { return s.sample().obs; })
      .def_property_readonly("state", [](const Simulator& s) { return s.sample().state; }, "The true State.")
      .def_property_readonly("t", [](const Simulator& s) { return s.sample().t; }, "Time of the current sample [s].")
      .def_property_readonly("k", [](const Simulator& s) { return s.sample().k; }, "Index of the current sample.")
      .def_property_readonly("reference", [](const Simulator& s) { return s.sample().ref; })
      .def_property_readonly("nominal", &Simulator::nominal, py::return_value_policy::reference_internal,
                             "The scenario's nominal model: f(theta, theta_dot), b(theta).")
      .def_property_readonly("done", &Simulator::done)
      .def_property_readonly("status", [](const Simulator& s) { return std::string(to_string(s.status())); })
      .def_property_readonly("reason", &Simulator::reason)
      .def_property_readonly("periods", &Simulator::periods, "N: the last sample is t = N control_period.")
      .def_property_readonly("control_period", [](const Simulator& s) { return s.config().control_period; })
      .def_property_readonly("max_abs_u", [](const Simulator& s) { return s.config().max_abs_u; })
      .def_property_readonly("track_half_length", [](const Simulator& s) { return s.config().track_half_length; })
      .def_property_readonly("pole_length", [](const Simulator& s) { return s.scenario().truth.params.pole_length; },
                             "The true pole length [m] (resolved from the URDF).")
      .def_property_readonly("scenario", [](const Simulator& s) { return PyScenario{s.scenario(), "scenario"}; });
}

}  // namespace cartpole::python
