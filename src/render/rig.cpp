#include "cartpole/render/rig.h"

#include <algorithm>
#include <cmath>

namespace cartpole {

std::vector<Impact> find_impacts(const Trajectory& trajectory, double half_length) {
  std::vector<Impact> impacts;
  if (!(half_length > 0.0)) return impacts;
  const auto& t = trajectory.column(Column::kT);
  const auto& x = trajectory.column(Column::kX);
  const auto& v = trajectory.column(Column::kXDot);
  constexpr double kMinReach = 0.01;  // [m]
  for (std::size_t r = 1; r < trajectory.rows(); ++r) {
    if (!std::isfinite(x[r]) || !std::isfinite(v[r]) || !std::isfinite(v[r - 1])) continue;
    const int side = x[r] >= 0.0 ? 1 : -1;
    const double approach = side * v[r - 1];  // speed into the stop on the row before [m/s]
    const double after = side * v[r];
    const double reach = std::max(kMinReach, approach * (t[r] - t[r - 1]));
    if (approach > kImpactSpeedThreshold && after <= 0.0 && side * x[r] >= half_length - reach) {
      impacts.push_back({t[r], side, approach});
    }
  }
  return impacts;
}

double impact_flash(const std::vector<Impact>& impacts, int side, double t, double duration) {
  // The last impact at or before t decides (impacts are in time order).
  const auto after = std::upper_bound(impacts.begin(), impacts.end(), t,
                                      [](double time, const Impact& i) { return time < i.t; });
  for (auto it = after; it != impacts.begin();) {
    --it;
    if (it->side != side) continue;
    const double age = t - it->t;
    return age < duration ? 1.0 - age / duration : 0.0;
  }
  return 0.0;
}

}  // namespace cartpole
