#pragma once
// k-step prediction of a recording (sim/recording.h): from a recorded state,
// simulate open loop with the recorded command (zero-order hold at the
// recording's times, through the scenario's actuator) and compare with what
// the rig did after each horizon. What `cartpole predict` reports and what
// `cartpole identify` minimises.
//
// Between rows k and k+1 the plant takes n = ceil((t_{k+1} - t_k) / sim.dt)
// equal steps, so every recorded time is reached exactly; the command of a
// step is the one held at its start time minus the actuator's delay
// (actuator.delay_periods control periods). A window starts with the
// actuator's lag settled on the command held just before it.
//
// A window's end row for horizon h is the row nearest t_start + h; it
// counts when it lies within half the recording's median interval of
// t_start + h (a horizon past the end, or into a gap, does not count).

#include <cstddef>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "cartpole/app/run_plan.h"
#include "cartpole/plant/plant.h"
#include "cartpole/sim/actuator.h"
#include "cartpole/sim/recording.h"

namespace cartpole {

inline constexpr std::size_t kNoRow = std::numeric_limits<std::size_t>::max();

struct PredictionWindows {
  std::size_t horizons = 0;
  std::vector<std::size_t> start;  // the windows' first rows
  std::vector<std::size_t> end;    // [window * horizons + h]: the end row, or kNoRow
  [[nodiscard]] std::size_t count() const { return start.size(); }
};

// Windows from every `stride`-th row; `horizons` [s] > 0.
[[nodiscard]] PredictionWindows make_windows(const Recording& rec, const std::vector<double>& horizons,
                                             std::size_t stride);

// Predicted minus recorded at each window's end rows, NaN where there is none.
struct PredictionErrors {
  std::vector<double> theta;  // wrapped to (-pi, pi] [rad], [window * horizons + h]
  std::vector<double> x;      // [m]
};

// The plan of the nominal model: the controllers' [nominal] body as an
// exact rigid-body plant, no friction, the command as the force (no
// actuator). A variant of `base` (run_plan.h): no file is read.
[[nodiscard]] RunPlan nominal_prediction_plan(const RunPlan& base);

class Predictor {
 public:
  // Predicts with the plan's plant (sim.plant), truth and actuator; builds
  // the plant, reads no file.
  explicit Predictor(const RunPlan& plan);
  // The states at rows start..last (start: the recorded state) into `out`.
  void simulate(const Recording& rec, std::size_t start, std::size_t last, std::vector<CartPoleState>& out);
  [[nodiscard]] PredictionErrors errors(const Recording& rec, const PredictionWindows& windows);

 private:
  std::unique_ptr<Plant> plant_;
  ActuatorParams actuator_;
  double dt_;
  double delay_;  // [s]
  std::vector<CartPoleState> path_;
};

// Root mean square per horizon, pooled over every counted window of `errors`.
struct HorizonRmse {
  std::vector<double> theta;  // [rad]
  std::vector<double> x;      // [m]
  std::vector<std::size_t> windows;
};
[[nodiscard]] HorizonRmse pooled_rmse(const std::vector<const PredictionErrors*>& errors, std::size_t horizons);

}  // namespace cartpole
