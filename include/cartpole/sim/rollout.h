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
//
// Row k is finished when row k+1 exists (its lumped Delta needs the next
// theta_dot): then it enters the metrics, is kept or dropped (log.every),
// and with a sink streams out in blocks, so memory is bounded by the block.

#include <atomic>
#include <limits>
#include <optional>
#include <string>

#include "cartpole/control/controller.h"
#include "cartpole/model/exact_model.h"
#include "cartpole/model/nominal_model.h"
#include "cartpole/plant/plant.h"
#include "cartpole/sim/actuator.h"
#include "cartpole/sim/constraint_monitor.h"
#include "cartpole/sim/disturbance.h"
#include "cartpole/sim/metrics.h"
#include "cartpole/sim/reference.h"
#include "cartpole/sim/sensor.h"
#include "cartpole/sim/trajectory.h"

namespace cartpole {

// kInterrupted: the stop token was set (SIGINT/SIGTERM); the trajectory ends
// at the last control period run. kControllerError: the controller threw
// (its reset, update or telemetry); the reason is the exception's text.
// kFell: the run lasted its duration but lost the pole by its task's
// measure (pole_fell, metrics.h); its metrics cover the whole horizon, so
// unlike the others it has no stopped_at.
enum class RolloutStatus { kOk, kDiverged, kTrackLimit, kInterrupted, kControllerError, kFell };

// Where Delta enters the plant: exactly on theta_ddot, or as the matched
// cart force Delta / b_true(theta).
enum class DisturbanceChannel { kPole, kCartForce };

// What the loop needs besides the plant, the controller, the reference and
// the disturbance. The scenario layer fills it (app/run_scenario.cpp).
struct RolloutConfig {
  double duration = 10.0;        // [s]
  double dt = 1e-3;              // physics step [s]
  double control_period = 1e-3;  // [s], a whole multiple of dt
  double max_abs_u = 1e5;        // |u| beyond this stops the run as diverged [N]
  CartPoleState initial;
  DisturbanceChannel channel = DisturbanceChannel::kPole;
  ActuatorParams actuator;
  SensorParams sensor;
  double track_half_length = 0.0;  // [m]; 0 = endless, ignored without a cart
  // For the lumped-disturbance column of controllers without a model.
  NominalModel nominal{NominalKind::kPaper, CartPoleParams{}};
  double settle_band = 0.02;  // |e1| band of the settling time [rad]
  Task task = Task::kTrack;   // what "fell" and "settled" mean (metrics.h)
  Constraints constraints;    // reported per bound, never enforced
};

[[nodiscard]] std::string_view to_string(RolloutStatus status);
// The run lasted its duration (ok, or fell): its metrics are a whole run's.
// The second form takes the status as written (summary.json, sweep.csv).
[[nodiscard]] bool lasted_its_duration(RolloutStatus status);
[[nodiscard]] bool lasted_its_duration(std::string_view status);

// When the controller's nominal b(x) was regularised near |theta| = pi/2.
struct RegularizationLog {
  std::size_t active_samples = 0;
  std::optional<double> first_active_at;  // [s]
  std::optional<double> last_active_at;   // [s]
};

struct RolloutResult {
  // The logged rows (every log_every-th period and the last); empty after a
  // streaming run, whose rows went to the sink.
  Trajectory trajectory;
  std::size_t samples = 0;  // rows logged, streamed or not
  Metrics metrics;          // over every control period, before decimation
  RolloutStatus status = RolloutStatus::kOk;
  std::optional<double> stopped_at;  // time of the failure [s]
  std::string reason;                // why it stopped, empty when ok
  RegularizationLog regularization;
  std::optional<double> first_half_pi_crossing;  // first t with |theta| >= pi/2 [s]
  ImpactLog impacts;  // at the track's end stops, on plants that have them
  ConstraintReport constraints;  // over every control period, like the metrics
};

struct RolloutOptions {
  const std::atomic<bool>* stop = nullptr;  // polled once per control period
  // Streaming: finished rows go to the sink in blocks of block_rows and are
  // dropped from memory. Null: the whole trajectory stays in the result.
  // 512 rows of 24 columns are ~100 kB: their pages are touched once, in
  // cache (each fresh page is a page fault, slow on a virtual machine).
  TrajectorySink* sink = nullptr;
  std::size_t block_rows = 512;
  std::size_t log_every = 1;  // keep every N-th period's row (log.every), and the last
  // Stops at this period's sample as if the stop token had been set there:
  // the replay of an interrupted run stops where the signal stopped it.
  std::size_t interrupt_at_period = std::numeric_limits<std::size_t>::max();
};

// Runs the loop on `plant` with `controller`, `reference` and
// `disturbance`. None is owned; the plant and the controller are reset first,
// the disturbance must be fresh (its random stream starts at its seed).
[[nodiscard]] RolloutResult run_rollout(const RolloutConfig& config, Plant& plant,
                                        Controller& controller, const Reference& reference,
                                        Disturbance& disturbance, const RolloutOptions& options = {});

}  // namespace cartpole
