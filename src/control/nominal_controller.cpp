#include "cartpole/control/nominal_controller.h"

#include <cmath>

#include "cartpole/control/sliding_math.h"

namespace cartpole {

NominalController::NominalController(const NominalModel& model, double b_floor_fraction)
    : model_(model), b_floor_(b_floor_fraction * std::abs(model.b(0.0))) {}

ModelInputs NominalController::model_inputs(const Observation& obs) {
  const NominalTerms nominal = model_.terms(obs.theta, obs.theta_dot);  // f and b of (32)
  return {nominal.f, regularized_gain(nominal.b, b_floor_, regularized_)};
}

}  // namespace cartpole
