#pragma once
// What a video shows of the rig beyond the cart and a rigid rod: the
// track's ends (end stops or the limit that ends the run), the impacts at
// the stops, and the tip mass. In: a run's resolved scenario.toml
// (track.half_length, track.end_stop, truth.tip_mass) and its trajectory.
// Pure data, no GL.

#include <vector>

#include "cartpole/sim/trajectory.h"

namespace cartpole {

// One impact of the cart at an end stop, as the trajectory shows it.
struct Impact {
  double t = 0.0;      // time of the first row after the impact [s]
  int side = 1;        // +1: the stop at +half_length, -1: the one at -half_length
  double speed = 0.0;  // cart speed into the stop on the row before [m/s]
};

struct RigLook {
  double half_length = 0.0;  // track.half_length [m]; 0 = an endless track (no ends drawn)
  bool bumpers = false;      // track.end_stop = "bumper": physical stops; false: the limit ends the run
  double tip_mass = 0.0;     // truth.tip_mass [kg]; > 0 draws a ball at the tip
  std::vector<Impact> impacts;  // in time order
};

// Slower approaches are resting contact, not impacts: the end stop's own
// restitution threshold (docs/truth.md, End stops) [m/s].
inline constexpr double kImpactSpeedThreshold = 0.2;

// The impacts in a trajectory with stops at +-half_length [m] (> 0): a row
// whose cart speed into a stop is below what the row before had, by at
// least that speed's sign (it stopped or rebounded), the row before moving
// into the stop faster than kImpactSpeedThreshold, and the cart within
// what that speed covers in one row (or 1 cm) of the stop. A trajectory
// without cart positions has none.
[[nodiscard]] std::vector<Impact> find_impacts(const Trajectory& trajectory, double half_length);

// How bright the flash of `side`'s stop is at time t [s]: 1 at an impact,
// fading linearly to 0 over `duration` [s] after it; 0 without one.
[[nodiscard]] double impact_flash(const std::vector<Impact>& impacts, int side, double t, double duration);

}  // namespace cartpole
