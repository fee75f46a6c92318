#pragma once
// The pole as a rigid body: a thin uniform rod of mass m and length L = 2l
// hinged at one end, with a point mass m_t at its far end (truth.tip_mass).
// The one place its mass properties are derived; the exact model, the
// Bullet plant's links, the flexible pole's segments and `validate` read
// them here.
//   mass             M = m + m_t                                    [kg]
//   first moment     S = m l + m_t 2l        about the hinge        [kg m]
//   hinge inertia    J = (4/3) m l^2 + m_t (2l)^2                   [kg m^2]
//   centre of mass   d = S / M               from the hinge         [m]
//   inertia about d  I = m (2l)^2/12 + m (d - l)^2 + m_t (2l - d)^2 (parallel axes) [kg m^2]
// m_t = 0 gives the rod's own expressions bit for bit (d = l, I = m (2l)^2/12).
//
// A pole cut into N equal segments (model/flexible_pole.h): segment i
// (0-based) is the body {m/N, L/N, m_t if i = N - 1 else 0}, its hinge i L/N
// from the pivot; straight, the segments' M, S and J sum to the pole's.

namespace cartpole {

struct PoleBody {
  double rod_mass = 0.0;  // m [kg]
  double length = 0.0;    // L = 2l [m]
  double tip_mass = 0.0;  // m_t [kg]

  // l = L / 2 [m].
  [[nodiscard]] double half_length() const { return 0.5 * length; }
  [[nodiscard]] double mass() const { return rod_mass + tip_mass; }
  [[nodiscard]] double first_moment() const { return rod_mass * half_length() + tip_mass * length; }
  // S g, summed term by term: m g l + m_t g 2l [N m].
  [[nodiscard]] double gravity_moment(double gravity) const {
    return rod_mass * gravity * half_length() + tip_mass * gravity * length;
  }
  [[nodiscard]] double hinge_inertia() const {
    const double l = half_length();
    return (4.0 / 3.0) * rod_mass * l * l + tip_mass * length * length;
  }
  [[nodiscard]] double com_distance() const;
  // About the centre of mass, transverse to the rod; 0 about its own axis.
  [[nodiscard]] double com_inertia() const;

  // Segment i (0-based) of the pole cut into `segments` equal pieces.
  [[nodiscard]] PoleBody segment(int i, int segments) const;
};

}  // namespace cartpole
