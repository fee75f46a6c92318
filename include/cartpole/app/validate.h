#pragma once
// validate: open-loop checks of the Bullet plant against the exact
// rigid-body equations (ExactPlant, RK4):
//   free swing from several states, a forced sine input, energy drift, the
//   input gain d(theta_ddot)/dF (magnitude and the sign of the paper's b) at
//   several angles, the injected disturbance, and Bullet's Euler error.
// Each check has a measured value and a bound; the report passes when all do.

#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "cartpole/model/cartpole_params.h"

namespace cartpole {

struct ValidationCheck {
  std::string name;
  double measured = 0.0;
  double bound = 0.0;   // passes when measured <= bound
  std::string unit;
  [[nodiscard]] bool passed() const { return measured <= bound; }
};

struct ValidationReport {
  std::vector<ValidationCheck> checks;
  [[nodiscard]] bool passed() const;
  [[nodiscard]] std::string table() const;  // markdown
  [[nodiscard]] nlohmann::ordered_json json() const;
};

// dt [s] physics step, duration [s] of each trajectory check.
[[nodiscard]] ValidationReport validate_bullet(const CartPoleParams& truth, double dt, double duration);

}  // namespace cartpole
