#include "cartpole/control/simple_controllers.h"

#include <cmath>

namespace cartpole {

double OpenLoopController::update(const Observation& obs, const ReferenceSample&, double) {
  return params_.amplitude * std::sin(params_.omega * obs.t);
}

void describe_params(OpenLoopParams& p, ParamVisitor& v) {
  v.real("amplitude", p.amplitude, kAnyReal, "N");
  v.real("omega", p.omega, kNonNegative, "rad/s");
}

ControllerEntry passive_entry() {
  ControllerEntry e;
  e.name = "passive";
  e.description = "u = 0, for free swings and plant checks";
  e.make = [](const ParamSet&, const ControllerContext&) -> std::unique_ptr<Controller> {
    return std::make_unique<PassiveController>();
  };
  return e;
}

ControllerEntry open_loop_entry() {
  ControllerEntry e;
  e.name = "open-loop";
  e.description = "u = amplitude sin(omega t), for forced-response checks";
  e.params = ParamSet(OpenLoopParams{});
  e.make = [](const ParamSet& p, const ControllerContext&) -> std::unique_ptr<Controller> {
    return std::make_unique<OpenLoopController>(p.get<OpenLoopParams>());
  };
  return e;
}

}  // namespace cartpole
