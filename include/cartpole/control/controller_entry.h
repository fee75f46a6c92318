#pragma once
// What a controller declares about itself for the registry: its name, a
// one-line description, its parameters (defaults, ranges, units: a ParamSet),
// the telemetry signals it exports, a cross-parameter check and its factory.
// Each controller defines its entry in its own file; the registry lists them.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "cartpole/base/params.h"
#include "cartpole/control/constraints.h"
#include "cartpole/control/controller.h"
#include "cartpole/model/nominal_model.h"

namespace cartpole {

// What a controller is built with besides its own parameters.
struct ControllerContext {
  NominalModel model;     // the scenario's [nominal] model
  double control_period;  // [s]
  Constraints constraints;  // the scenario's [constraints], for designs that respect them
};

struct ControllerEntry {
  std::string name;         // e.g. "aftsmc-do"; its table is [controller.<name>]
  std::string description;  // one line
  ParamSet params;          // the defaults; describes every key
  std::vector<SignalSpec> signals;
  std::function<std::unique_ptr<Controller>(const ParamSet&, const ControllerContext&)> make;
  // Checks across keys and against the context; returns "" when valid, else
  // a message naming the keys with `prefix` ("controller.<name>.") before them.
  std::function<std::string(const ParamSet&, const ControllerContext&, const std::string& prefix)>
      check = [](const ParamSet&, const ControllerContext&, const std::string&) { return std::string(); };
};

}  // namespace cartpole
