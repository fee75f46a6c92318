#pragma once
// The truth a plant simulates ([truth]): body parameters, from the URDF
// unless a truth.* key overrides them, and friction. The controllers never
// see it.

#include <limits>
#include <string>

#include "cartpole/model/cartpole_params.h"
#include "cartpole/model/exact_model.h"

namespace cartpole {

struct TruthSpec {
  static constexpr double kFromUrdf = std::numeric_limits<double>::quiet_NaN();
  std::string urdf;  // path; empty = the shipped assets/cartpole.urdf
  // cart_mass, pole_mass, pole_length: NaN until resolved from the URDF.
  CartPoleParams params{kFromUrdf, kFromUrdf, kFromUrdf, 9.81};
  Friction friction;
};

}  // namespace cartpole
