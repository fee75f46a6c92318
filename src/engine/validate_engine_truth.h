#pragma once
// The engine-only truth checks of validate (docs/truth.md), each against an
// independent computation: end stops, the flexible pole, pole-rail contact;
// and the helpers validate_bullet.cpp shares with them.

#include <algorithm>
#include <cmath>
#include <string>

#include "cartpole/app/validate.h"
#include "cartpole/model/cartpole_params.h"
#include "cartpole/plant/plant.h"

namespace cartpole {

struct Deviation {
  double theta = 0.0;  // max |theta_a - theta_b| [rad]
  double x = 0.0;      // max |x_a - x_b| [m]
};

// Runs both plants from `start` under the force F(t) and returns the worst gap.
template <class Force>
Deviation compare_plants(Plant& a, Plant& b, const CartPoleState& start, double dt, double duration,
                         Force force) {
  a.reset(start);
  b.reset(start);
  Deviation worst;
  const auto steps = static_cast<long>(std::llround(duration / dt));
  for (long k = 0; k < steps; ++k) {
    const PlantInput input{force(static_cast<double>(k) * dt), 0.0};
    a.step(input, dt);
    b.step(input, dt);
    worst.theta = std::max(worst.theta, std::abs(a.state().theta - b.state().theta));
    worst.x = std::max(worst.x, std::abs(a.state().x - b.state().x));
  }
  return worst;
}

// A check's name with one number in it (printf format).
[[nodiscard]] std::string check_label(const char* format, double v);

// Mean period of a sampled signal from its upward zero crossings, each
// located by linear interpolation within its step.
class UpwardCrossings {
 public:
  explicit UpwardCrossings(double initial) : previous_(initial) {}
  // The signal's value at the end of step k (time (k + 1) dt).
  void add(long k, double value, double dt);
  [[nodiscard]] int count() const { return count_; }
  // 0 with fewer than two crossings [s].
  [[nodiscard]] double mean_period() const;

 private:
  double previous_;
  double first_ = -1.0;
  double last_ = -1.0;
  int count_ = 0;
};

void add_end_stop_checks(const CartPoleParams& truth, double dt, ValidationReport& report);
void add_flexible_pole_checks(const CartPoleParams& truth, double dt, double duration, ValidationReport& report);
void add_pole_contact_check(const CartPoleParams& truth, double dt, ValidationReport& report);

// Every check of validate (app/validate.h): what validate_bullet runs, here
// in the Bullet module (bullet_module.cpp).
[[nodiscard]] ValidationReport run_bullet_validation(const CartPoleParams& truth, double dt, double duration);

}  // namespace cartpole
