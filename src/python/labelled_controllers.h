#pragma once
// The `controllers` argument of compare() and audit(): {label: registered
// name or Python controller}, or a list of either (a name labels itself, a
// Python controller is labelled "python:<Class>").

#include <vector>

#include <pybind11/pybind11.h>

#include "cartpole/app/compare.h"
#include "cartpole/scenario/registry.h"

namespace cartpole::python {

// Each as a CompareController: a registered name resolved in `registry`
// (ValueError naming "controllers" and the registered names), a Python
// controller as an entry that builds a copy.deepcopy of it for each run, so
// that runs (parallel ones too) share no controller state.
[[nodiscard]] std::vector<CompareController> labelled_controllers(const pybind11::object& controllers,
                                                                  const Registry& registry);

}  // namespace cartpole::python
