#pragma once
// The truth a plant simulates ([truth]): body parameters, from the URDF
// unless a truth.* key overrides them, and friction. The controllers never
// see it.

#include <cstdint>
#include <limits>
#include <string>

#include "cartpole/model/cartpole_params.h"
#include "cartpole/model/exact_model.h"

namespace cartpole {

// Engine-only truth (docs/truth.md): effects the rigid-body equations of
// exact_model.h lack. Every value 0 = off; the exact plant ignores them.
struct EngineTruth {
  double cart_coulomb = 0.0;   // kinetic dry friction on the cart [N]
  double cart_static = 0.0;    // stiction limit on the cart [N]; 0 = cart_coulomb
  double pivot_coulomb = 0.0;  // dry friction torque at the pivot [N m]
  double tip_mass = 0.0;       // point mass at the pole's tip [kg] (a sensor, a weight)
  // Flexible pole (model/flexible_pole.h): N rigid segments on spring-damper
  // joints; 1 = rigid. The first bending mode (pivot clamped, no gravity) has
  // pole_bending_hz and damping ratio pole_damping_ratio.
  std::uint64_t pole_segments = 1;
  double pole_bending_hz = 0.0;      // [Hz]
  double pole_damping_ratio = 0.02;  // of the first bending mode
  // End stops (track.end_stop = "bumper"): the cart's travel ends at
  // |x| = end_stop_half_length with Newton impacts of restitution e; 0 = none.
  double end_stop_half_length = 0.0;  // [m]
  double restitution = 0.5;
  // The pole collides with the rail, whose top is pivot_height below the pivot.
  bool pole_contact = false;
  double pivot_height = 0.1;  // [m]
  [[nodiscard]] bool has_dry_friction() const {
    return cart_coulomb > 0.0 || cart_static > 0.0 || pivot_coulomb > 0.0;
  }
  [[nodiscard]] bool is_flexible() const { return pole_segments > 1; }
  [[nodiscard]] bool has_end_stops() const { return end_stop_half_length > 0.0; }
  // The stiction limit in force: cart_static, or cart_coulomb when it is 0.
  [[nodiscard]] double cart_stiction() const { return cart_static > 0.0 ? cart_static : cart_coulomb; }
};

// NaN values are taken from the URDF when the truth is resolved
// (app/plants.h): the body, the joints' <dynamics> and the tip's point
// masses; a truth.* key that is set overrides the file.
struct TruthSpec {
  static constexpr double kFromUrdf = std::numeric_limits<double>::quiet_NaN();
  std::string urdf;  // path; empty = the shipped assets/cartpole.urdf
  CartPoleParams params{kFromUrdf, kFromUrdf, kFromUrdf, 9.81};
  Friction friction{kFromUrdf, kFromUrdf};
  // cart_coulomb, cart_static, pivot_coulomb, tip_mass.
  EngineTruth engine{kFromUrdf, 0.0, kFromUrdf, kFromUrdf};
};

}  // namespace cartpole
