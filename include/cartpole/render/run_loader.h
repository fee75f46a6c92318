#pragma once
// A saved rollout as the renderer needs it. In: a run directory holding
// trajectory.csv (required), summary.json (fields "controller", "plant") and
// scenario.toml (truth.pole_length, truth.tip_mass, track.half_length,
// track.end_stop; optional). Out: the trajectory, labels, the true pole
// length and what else of the rig a video draws (rig.h).

#include <string>

#include "cartpole/render/rig.h"
#include "cartpole/sim/trajectory.h"

namespace cartpole {

struct RunToRender {
  std::string name;        // folder name, used when summary.json has no label
  std::string controller;  // summary.json "controller", e.g. "aftsmc_do"
  std::string plant;       // summary.json "plant", e.g. "bullet"
  std::string status;      // summary.json "status", e.g. "ok", "diverged"; may be empty
  double pole_length = 0.5;  // full pole length 2l of the truth [m]
  RigLook rig;               // track ends and tip mass; impacts are found when rendering
  Trajectory trajectory;     // t strictly increasing; t, theta finite; x finite or all NaN
};

// False when the trajectory has no cart position at all (the "paper" plant
// models theta only): the cart is then drawn at rest at x = 0.
[[nodiscard]] bool has_cart_position(const Trajectory& trajectory);

// Default pole length when scenario.toml does not give truth.pole_length [m].
inline constexpr double kDefaultPoleLength = 0.5;

// Loads a run directory. Throws InputError naming the file (and key or row)
// when trajectory.csv is missing or malformed, summary.json is not JSON, or
// truth.pole_length is not a positive length, or a rig key is malformed.
[[nodiscard]] RunToRender load_run(const std::string& run_dir);

// Checks what the renderer relies on: at least one row, t finite and strictly
// increasing, theta finite, x finite in every row or in none. `source`
// names the run in the message.
void validate_run_trajectory(const Trajectory& trajectory, const std::string& source);

}  // namespace cartpole
