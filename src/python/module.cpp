// cartpole_smc._core: Python bindings of the testbed (pybind11).
#include <pybind11/pybind11.h>

#include "bindings.h"
#include "cartpole/base/errors.h"

PYBIND11_MODULE(_core, m) {
  m.doc() = "cartpole-smc: scenarios, runs, a stepping simulator and an offscreen renderer";
  // Bad input raises ValueError (the subclass InputError) with the line the CLI prints.
  pybind11::register_exception<cartpole::InputError>(m, "InputError", PyExc_ValueError);
  m.attr("ASSET_DIR") = CARTPOLE_ASSET_DIR;  // the assets/ folder of the source tree this was built from
  cartpole::python::bind_types(m);
  cartpole::python::bind_scenario(m);
  cartpole::python::bind_run(m);
  cartpole::python::bind_simulator(m);
  cartpole::python::bind_renderer(m);
}
