#pragma once
// The rollout loop: the only place that knows about time.
//
//   for k = 0 .. N (t_k = k T, T = control period):
//     measure  y_k   = sensor(plant state)            (noise, quantisation)
//     control  u_k   = controller.update(y_k, x_d(t_k), T)     (held over T)
//     check    u_k finite and |u_k| <= sim.max_abs_u, else stop "diverged"
//     log      row k
//     physics  M = T / dt substeps, each with the actuator's force (delay,
//              saturation, lag) and Delta(x, t) at the substep's start state
//     check    state finite, else "diverged"; |x| on the track, else
//              "track_limit"

#include <optional>
#include <string>

#include "cartpole/control/controller.h"
#include "cartpole/plant/plant.h"
#include "cartpole/scenario/scenario.h"
#include "cartpole/sim/trajectory.h"

namespace cartpole {

enum class RolloutStatus { kOk, kDiverged, kTrackLimit };

[[nodiscard]] std::string_view to_string(RolloutStatus status);

// When the controller's nominal b(x) was regularised near |theta| = pi/2.
struct RegularizationLog {
  std::size_t active_samples = 0;
  std::optional<double> first_active_at;  // [s]
  std::optional<double> last_active_at;   // [s]
};

struct RolloutResult {
  Trajectory trajectory;
  RolloutStatus status = RolloutStatus::kOk;
  std::optional<double> stopped_at;  // time of the failure [s]
  std::string reason;                // why it stopped, empty when ok
  RegularizationLog regularization;
  std::optional<double> first_half_pi_crossing;  // first t with |theta| >= pi/2 [s]
};

// Runs `scenario` on `plant` with `controller`. Neither is owned; both are
// reset first.
[[nodiscard]] RolloutResult run_rollout(const Scenario& scenario, Plant& plant,
                                        Controller& controller);

}  // namespace cartpole
