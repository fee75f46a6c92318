#include "cartpole/sim/constraint_monitor.h"

#include <algorithm>
#include <cmath>

#include "cartpole/sim/metrics.h"

namespace cartpole {

ConstraintMonitor::ConstraintMonitor(const Constraints& constraints) {
  for (std::size_t i = 0; i < kBoundCount; ++i) report_.bounds[i].bound = constraints.max[i];
}

void ConstraintMonitor::check(Bound b, double magnitude, double period) {
  BoundViolations& v = report_.bounds[static_cast<std::size_t>(b)];
  // A NaN (no cart, a refused command) violates nothing.
  if (!(v.bound > 0.0) || !(magnitude > v.bound)) return;
  ++v.periods;
  v.time += period;
  v.largest = std::max(v.largest, magnitude - v.bound);
}

void ConstraintMonitor::add(const Trajectory& tr, std::size_t k, double t_next) {
  const double t = tr.get(k, Column::kT);
  const double period = std::isnan(t_next) ? 0.0 : t_next - t;
  const double u = tr.get(k, Column::kU);
  check(Bound::kX, std::abs(tr.get(k, Column::kX)), period);
  check(Bound::kXDot, std::abs(tr.get(k, Column::kXDot)), period);
  check(Bound::kTheta, std::abs(wrapped_angle_error(tr.get(k, Column::kTheta), 0.0)), period);
  check(Bound::kThetaDot, std::abs(tr.get(k, Column::kThetaDot)), period);
  check(Bound::kU, std::abs(u), period);
  check(Bound::kDu, std::abs(u - u_previous_) / (t - t_previous_), period);
  u_previous_ = u;
  t_previous_ = t;
}

}  // namespace cartpole
