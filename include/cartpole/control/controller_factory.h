#pragma once
// Builds the controller a scenario names, with its nominal model.

#include <memory>

#include "cartpole/control/controller.h"
#include "cartpole/scenario/scenario.h"

namespace cartpole {

[[nodiscard]] std::unique_ptr<Controller> make_controller(const Scenario& scenario);

}  // namespace cartpole
