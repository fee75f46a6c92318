// cartpole_smc._core: Python bindings of the testbed (pybind11).
#include <pybind11/pybind11.h>

#include "bindings.h"
#include "cartpole/base/errors.h"
#include "python_controller.h"

PYBIND11_MODULE(_core, m) {
  m.doc() = "cartpole-smc: scenarios, runs, a stepping simulator and an offscreen renderer";
  // Bad input raises ValueError (the subclass InputError) with the line the CLI prints.
  pybind11::register_exception<cartpole::InputError>(m, "InputError", PyExc_ValueError);
  // KeyboardInterrupt or SystemExit raised in a Python controller comes back as it was raised.
  pybind11::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const cartpole::python::PythonAbort& e) {
      pybind11::error_already_set error = e.error();
      error.restore();
    }
  });
  m.attr("ASSET_DIR") = CARTPOLE_ASSET_DIR;  // the assets/ folder of the source tree this was built from
  cartpole::python::bind_types(m);
  cartpole::python::bind_scenario(m);
  cartpole::python::bind_run(m);
  cartpole::python::bind_compare(m);
  cartpole::python::bind_audit(m);
  cartpole::python::bind_sweep(m);
  cartpole::python::bind_simulator(m);
  cartpole::python::bind_renderer(m);
}
