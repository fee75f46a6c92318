#include "cartpole/control/simple_controllers.h"

#include <cmath>

namespace cartpole {

double OpenLoopController::update(const Observation& obs, const ReferenceSample&, double) {
  return params_.amplitude * std::sin(params_.omega * obs.t);
}

}  // namespace cartpole
