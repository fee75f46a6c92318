#pragma once
// The engine-only truth checks of validate (docs/truth.md), each against an
// independent computation: end stops, the flexible pole, pole-rail contact.

#include "cartpole/app/validate.h"
#include "cartpole/model/cartpole_params.h"

namespace cartpole {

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

}  // namespace cartpole
