// The small value types a controller and a simulator exchange.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "bindings.h"
#include "cartpole/control/constraints.h"
#include "cartpole/control/controller.h"
#include "cartpole/control/controller_entry.h"
#include "cartpole/model/exact_model.h"
#include "cartpole/model/nominal_model.h"

namespace py = pybind11;

namespace cartpole::python {

py::array_t<double> state_array(double x, double x_dot, double theta, double theta_dot) {
  py::array_t<double> out(4);
  double* p = out.mutable_data();
  p[0] = x;
  p[1] = x_dot;
  p[2] = theta;
  p[3] = theta_dot;
  return out;
}

void bind_types(py::module_& m) {
  py::class_<Observation>(m, "Observation", "The measured state at one control instant (what a controller sees).")
      .def(py::init([](double t, double x, double x_dot, double theta, double theta_dot) {
             return Observation{t, x, x_dot, theta, theta_dot};
           }),
           py::arg("t") = 0.0, py::arg("x") = 0.0, py::arg("x_dot") = 0.0, py::arg("theta") = 0.0,
           py::arg("theta_dot") = 0.0)
      .def_readonly("t", &Observation::t, "time [s]")
      .def_readonly("x", &Observation::x, "cart position [m] (NaN on plants without a cart)")
      .def_readonly("x_dot", &Observation::x_dot, "cart velocity [m/s] (NaN on plants without a cart)")
      .def_readonly("theta", &Observation::theta, "pole angle from upright [rad]")
      .def_readonly("theta_dot", &Observation::theta_dot, "pole rate [rad/s]")
      .def("to_numpy",
           [](const Observation& o) { return state_array(o.x, o.x_dot, o.theta, o.theta_dot); },
           "[x, x_dot, theta, theta_dot] as float64")
      .def("__repr__", [](const Observation& o) {
        return py::str("Observation(t={}, x={}, x_dot={}, theta={}, theta_dot={})")
            .format(o.t, o.x, o.x_dot, o.theta, o.theta_dot);
      });

  py::class_<ReferenceSample>(m, "ReferenceSample", "The reference x_d at one instant and its derivatives.")
      .def(py::init([](double value, double rate, double accel) { return ReferenceSample{value, rate, accel}; }),
           py::arg("value") = 0.0, py::arg("rate") = 0.0, py::arg("accel") = 0.0)
      .def_readonly("value", &ReferenceSample::value, "x_d [rad]")
      .def_readonly("rate", &ReferenceSample::rate, "x_d_dot [rad/s]")
      .def_readonly("accel", &ReferenceSample::accel, "x_d_ddot [rad/s^2]")
      .def("__repr__", [](const ReferenceSample& r) {
        return py::str("ReferenceSample(value={}, rate={}, accel={})").format(r.value, r.rate, r.accel);
      });

  py::class_<CartPoleState>(m, "State", "The true plant state.")
      .def_readonly("x", &CartPoleState::x, "cart position [m]")
      .def_readonly("x_dot", &CartPoleState::x_dot, "cart velocity [m/s]")
      .def_readonly("theta", &CartPoleState::theta, "pole angle from upright [rad]")
      .def_readonly("theta_dot", &CartPoleState::theta_dot, "pole angular velocity [rad/s]")
      .def("to_numpy",
           [](const CartPoleState& s) { return state_array(s.x, s.x_dot, s.theta, s.theta_dot); },
           "[x, x_dot, theta, theta_dot] as float64")
      .def("__repr__", [](const CartPoleState& s) {
        return py::str("State(x={}, x_dot={}, theta={}, theta_dot={})").format(s.x, s.x_dot, s.theta, s.theta_dot);
      });

  py::class_<NominalModel>(m, "NominalModel", "The controllers' model theta_ddot = f(theta, theta_dot) + b(theta) u.")
      .def(py::init([](const std::string& kind, double cart_mass, double pole_mass, double pole_length,
                       double gravity) {
             NominalKind k = NominalKind::kPaper;
             for (NominalKind c : {NominalKind::kPaper, NominalKind::kExact, NominalKind::kDoubleIntegrator}) {
               if (to_string(c) == kind) k = c;
             }
             if (to_string(k) != kind) {
               throw py::value_error("kind must be paper, exact or double-integrator (as nominal.model), got " + kind);
             }
             return NominalModel(k, CartPoleParams{cart_mass, pole_mass, pole_length, gravity});
           }),
           py::arg("kind") = "paper", py::arg("cart_mass") = 1.0, py::arg("pole_mass") = 0.1,
           py::arg("pole_length") = 0.5, py::arg("gravity") = 9.81,
           "A model as [nominal] declares one (pole_length is the full length 2l [m]); a Python controller's\n"
           "nominal_model attribute names the model its command is computed from (the lumped-Delta column).")
      .def_property_readonly("kind", [](const NominalModel& n) { return std::string(to_string(n.kind())); })
      .def("f", &NominalModel::f, py::arg("theta"), py::arg("theta_dot"), "f(x) [rad/s^2]")
      .def("b", &NominalModel::b, py::arg("theta"), "b(x) [rad/(s^2 N)]");

  py::class_<Constraints>(m, "Constraints", "The scenario's [constraints]: magnitudes, 0 = no bound.")
      .def("__getattr__", [](const Constraints& c, const std::string& key) {
        for (const BoundInfo& b : kBounds) {
          if (key == b.key) return c[b.bound];
        }
        throw py::attribute_error("Constraints has no bound " + key);
      })
      .def("to_dict", [](const Constraints& c) {
        py::dict d;
        for (const BoundInfo& b : kBounds) d[b.key] = c[b.bound];
        return d;
      }, "{x_max, x_dot_max, theta_max, theta_dot_max, u_max, du_max}");

  py::class_<ControllerContext>(m, "ControllerContext",
                                "What a controller is built with: handed to a Python controller's configure(context).")
      .def_readonly("model", &ControllerContext::model, "the scenario's [nominal] model")
      .def_readonly("control_period", &ControllerContext::control_period, "[s]")
      .def_readonly("constraints", &ControllerContext::constraints, "the scenario's [constraints]");
}

}  // namespace cartpole::python
