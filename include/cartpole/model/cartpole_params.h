#pragma once
// Physical parameters of a cart-pole with a uniform-rod pole.
//
// Sign convention used everywhere in this project (docs/paper-notes.md, §1):
//   x      cart position along the rail, positive to the right        [m]
//   theta  pole angle from upright, positive counter-clockwise about
//          +z when x points right and y points up; the pole's tip is at
//          (x - 2l sin(theta), 2l cos(theta))                         [rad]
//   u      horizontal force on the cart, positive along +x            [N]
// With this convention a positive u gives a positive theta_ddot near upright,
// which is the sign of the paper's b(x) (eq. 32).

#include <string>

namespace cartpole {

struct CartPoleParams {
  double cart_mass = 1.0;    // m_c [kg]
  double pole_mass = 0.1;    // m_p [kg]
  double pole_length = 0.5;  // 2l, full pole length [m]
  double gravity = 9.81;     // g [m/s^2]

  // l: pivot-to-centre-of-mass distance [m].
  [[nodiscard]] double half_length() const { return 0.5 * pole_length; }
  // m_c + m_p [kg].
  [[nodiscard]] double total_mass() const { return cart_mass + pole_mass; }
  // Pole inertia about its centre of mass, m_p (2l)^2 / 12 [kg m^2].
  [[nodiscard]] double pole_inertia_com() const {
    return pole_mass * pole_length * pole_length / 12.0;
  }
};

}  // namespace cartpole
