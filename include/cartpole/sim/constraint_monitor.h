#pragma once
// How a run kept the [constraints] (control/constraints.h), computed online
// from every finished row like the metrics: for each bound that is set, the
// number of control periods whose sample violated it (|value| > bound), the
// time in violation (the sum of those periods) and the largest violation
// (max |value| - bound, 0 when none). No allocation per row.

#include <array>
#include <cstddef>
#include <limits>

#include "cartpole/control/constraints.h"
#include "cartpole/sim/trajectory.h"

namespace cartpole {

struct BoundViolations {
  double bound = 0.0;             // 0 = not set: nothing measured
  std::size_t periods = 0;        // samples past the bound
  double time = 0.0;              // [s] the periods' total length
  double largest = 0.0;           // max |value| - bound, in the bound's unit
};

struct ConstraintReport {
  std::array<BoundViolations, kBoundCount> bounds{};
  [[nodiscard]] const BoundViolations& operator[](Bound b) const { return bounds[static_cast<std::size_t>(b)]; }
};

class ConstraintMonitor {
 public:
  explicit ConstraintMonitor(const Constraints& constraints);
  // Row k with the time of the next sample (NaN for the last row: its period is 0).
  void add(const Trajectory& tr, std::size_t row, double t_next);
  [[nodiscard]] const ConstraintReport& report() const { return report_; }

 private:
  void check(Bound b, double magnitude, double period);

  ConstraintReport report_;
  double u_previous_ = std::numeric_limits<double>::quiet_NaN();
  double t_previous_ = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace cartpole
