#pragma once
// The rules a resolved truth keeps (docs/truth.md), each checked here once
// with one message naming the scenario key it comes from. resolve_truth
// (app/plants.h) refuses a scenario that breaks one with that message as an
// InputError; the Bullet plant refuses a truth built by hand with the same
// message as std::invalid_argument. The model functions below them
// (model/flexible_pole.h) take a truth that keeps them.
//
//   truth.cart_mass, truth.pole_mass, truth.pole_length   finite, > 0
//   truth.gravity                                         finite
//   truth.tip_mass, truth.cart_coulomb, truth.cart_static,
//   truth.pivot_coulomb                                   finite, >= 0
//   truth.cart_static                                     0 or >= truth.cart_coulomb
//   truth.pole_segments                                   >= 1
//   truth.pole_bending_hz                                 finite, > 0 when truth.pole_segments > 1
//   truth.pole_damping_ratio, track.restitution           in [0, 1]
//   track.half_length (the end stops)                     finite, >= 0
//   truth.pivot_height                                    finite, > 0

#include <string>

#include "cartpole/model/cartpole_params.h"
#include "cartpole/plant/truth.h"

namespace cartpole {

// "" when `body` and `engine` keep every rule above, else the first broken
// one, e.g. "truth.tip_mass = -0.01: must be a finite number in [0, inf)".
[[nodiscard]] std::string broken_truth_rule(const CartPoleParams& body, const EngineTruth& engine);

}  // namespace cartpole
