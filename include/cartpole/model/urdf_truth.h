#pragma once
// URDF file -> true cart-pole parameters (m_c, m_p, 2l; g stays 9.81 m/s^2).
//
// In:  a URDF (assets/cartpole.urdf documents the layout) with exactly two
//      joints: a `prismatic` joint from the root link (the world-fixed rail)
//      to the cart, and a `continuous` joint from the cart to the pole.
// Out: CartPoleParams with
//      cart_mass   = mass of the prismatic joint's child link         [kg]
//      pole_mass   = mass of the continuous joint's child link        [kg]
//      pole_length = 2 |pivot -> pole centre of mass|                 [m]
// Checked, each failure an InputError "<path>: <what is wrong>":
//      the file opens and parses; the two joints exist and form the chain
//      rail -> cart -> pole; masses are finite and > 0; with the root frame
//      as the world (z up) the prismatic axis is +x, the pole axis is -y and
//      the pole's centre of mass is straight above the pivot at theta = 0
//      (the project's sign convention, cartpole_params.h); the pole's inertia
//      about the joint axis through its centre of mass equals a uniform rod's
//      m_p (2l)^2 / 12 within 1e-9 relative.
//
// Not thread-safe while parsing: urdfdom reports parse errors through
// console_bridge's process-wide output handler, which is swapped for the
// duration of the parse to capture the message.

#include <string>

#include "cartpole/model/cartpole_params.h"

namespace cartpole {

// Throws InputError (cartpole/base/errors.h) on any problem listed above.
[[nodiscard]] CartPoleParams load_cartpole_urdf(const std::string& path);
// The same checks on URDF text; `origin` names it in messages.
[[nodiscard]] CartPoleParams parse_cartpole_urdf(const std::string& xml, const std::string& origin);

}  // namespace cartpole
