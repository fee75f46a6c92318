#include "cartpole/model/pole_body.h"

namespace cartpole {

double PoleBody::com_distance() const {
  if (tip_mass == 0.0) return half_length();
  return first_moment() / mass();
}

double PoleBody::com_inertia() const {
  const double rod = rod_mass * length * length / 12.0;
  if (tip_mass == 0.0) return rod;
  const double half = half_length();
  const double d = com_distance();
  return rod + rod_mass * (d - half) * (d - half) + tip_mass * (length - d) * (length - d);
}

PoleBody PoleBody::segment(int i, int segments) const {
  return {rod_mass / segments, length / segments, i + 1 == segments ? tip_mass : 0.0};
}

}  // namespace cartpole
