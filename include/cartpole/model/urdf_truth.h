#pragma once
// URDF file -> the true cart-pole (docs/truth.md, "The URDF").
//
// In:  a URDF (assets/cartpole.urdf documents the layout; the tip-mass and
//      segmented variants are assets/cartpole-tipmass.urdf and
//      tests/) whose joints form the chain
//        root (the world-fixed rail) -prismatic-> cart
//             -continuous or revolute-> pole segment 1
//             [-revolute or continuous-> segment 2 ...]
//      plus fixed joints for attachments: below the cart (merged into it:
//      the cart only translates, so they add mass and nothing else) and at
//      the last segment's tip (point masses, merged into the tip mass).
// Out: UrdfTruth with
//      cart_mass     = cart link + its fixed attachments               [kg]
//      pole_mass     = sum of the segments                             [kg]
//      pole_length   = sum of the segment lengths, each 2 |joint -> centre of mass| [m]
//      pole_segments = number of segments (1 = rigid)
//      tip_mass      = sum of the tip point masses                     [kg]
//      <dynamics damping="c" friction="mu"/> of the prismatic joint: cart
//      viscous c [N s/m] and Coulomb mu [N]; of the pivot: pivot viscous
//      [N m s/rad] and Coulomb [N m]. 0 when absent.
// Checked, each failure an InputError "<path>: <what is wrong>": the file
//      opens and parses; the chain is as above (anything else is named, with
//      the expected chain); masses finite and > 0; with the root frame as
//      the world (z up) the prismatic axis is +x, every pole joint's axis is
//      -y and each segment's centre of mass is straight above its joint at
//      theta = 0 (the project's sign convention, cartpole_params.h); each
//      segment is a uniform rod (inertia m L^2/12 about the joint axis within
//      1e-9 relative), all alike, each joint at the end of the segment
//      before; bending joints carry no <dynamics> (their spring-damper is
//      truth.pole_bending_hz / pole_damping_ratio); a tip attachment sits on
//      the axis at the tip and has no inertia of its own.
//
// Not thread-safe while parsing: urdfdom reports parse errors through
// console_bridge's process-wide output handler, which is swapped for the
// duration of the parse to capture the message.

#include <cstdint>
#include <string>

#include "cartpole/model/cartpole_params.h"
#include "cartpole/model/exact_model.h"

namespace cartpole {

struct UrdfTruth {
  CartPoleParams params;
  Friction friction;              // viscous, from <dynamics damping>
  double cart_coulomb = 0.0;      // [N], from the slider's <dynamics friction>
  double pivot_coulomb = 0.0;     // [N m], from the pivot's <dynamics friction>
  double tip_mass = 0.0;          // [kg]
  std::uint64_t pole_segments = 1;
};

// Throws InputError (cartpole/base/errors.h) on any problem listed above.
[[nodiscard]] UrdfTruth load_urdf_truth(const std::string& path);
// The same checks on URDF text; `origin` names it in messages.
[[nodiscard]] UrdfTruth parse_urdf_truth(const std::string& xml, const std::string& origin);

}  // namespace cartpole
