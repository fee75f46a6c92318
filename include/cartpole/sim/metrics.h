#pragma once
// Performance metrics of one rollout, computed from its trajectory with the
// tracking error e1 = wrap(theta - theta_ref), wrapped to (-pi, pi] so that a
// pole one turn away is upright (a swing-up ending at theta = 2 pi has
// e1 = 0), and the sample period T (left-rectangle integrals).
//
//   iae  = sum |e1| T          ise  = sum e1^2 T        itae = sum t |e1| T
//   settling_time: the first time after which |e1| stays below settle_band
//   tail = the last half of the run: rms_e1_tail, max_abs_e1_tail
//   max_abs_u, u_energy = sum u^2 T, u_total_variation = sum |u_k - u_k-1|
//   delta_rms_error: RMS of Delta - Delta_hat over t >= 1 s, for controllers
//   exporting a "delta_hat" signal (an observer's estimate),
//   lumped_delta_rms_error: the same against delta_lumped, the uncertainty
//   the observer actually faces (model error included)
//   the cart: max_abs_x, final_abs_x, track_margin = half_length - max |x|,
//   end_stop_impacts and max_impact_speed (from the plant's ImpactLog)
//   the pole: time_to_fall = the first t with |e1| >= pi/2 (tasks that start
//   upright: track, balance), upright_fraction = sum T over |wrap(theta)| <
//   pi/2, divided by the horizon covered

#include <cstddef>
#include <limits>
#include <optional>

#include "cartpole/sim/trajectory.h"

namespace cartpole {

// What a scenario asks of the controller (scenario key task.kind): follow
// theta_ref (track), hold the pole upright (balance), or bring it up from
// hanging (swing_up). A swing-up has no time to fall: it starts down.
enum class Task { kTrack, kBalance, kSwingUp };

// e1 = a - b wrapped to (-pi, pi].
[[nodiscard]] double wrapped_angle_error(double a, double b);

struct Metrics {
  double iae = 0.0;                       // [rad s]
  double ise = 0.0;                       // [rad^2 s]
  double itae = 0.0;                      // [rad s^2]
  std::optional<double> settling_time;    // [s]; none if it never settles
  // Tail metrics are NaN (null in summary.json) if the run stopped before the tail.
  double rms_e1_tail = std::numeric_limits<double>::quiet_NaN();      // [rad]
  double max_abs_e1_tail = std::numeric_limits<double>::quiet_NaN();  // [rad]
  double horizon = 0.0;                   // time the integrals cover: last sample [s]
  double max_abs_u = 0.0;                 // [N]
  double u_energy = 0.0;                  // [N^2 s]
  double u_total_variation = 0.0;         // [N]
  std::optional<double> delta_rms_error;  // vs the injected Delta (33) [rad/s^2]
  std::optional<double> lumped_delta_rms_error;  // vs delta_lumped [rad/s^2]
  std::optional<double> max_abs_x;        // [m]; none on plants without a cart
  std::optional<double> final_abs_x;      // [m]; likewise
  std::optional<double> track_margin;     // half_length - max |x| [m]; none on an endless track
  std::optional<double> end_stop_impacts;   // count; none on plants without end stops
  std::optional<double> max_impact_speed;   // [m/s]; likewise
  std::optional<double> time_to_fall;     // [s]; none if it never fell or the task is a swing-up
  std::optional<double> upright_fraction; // [1]; none for a run of one sample
  // |e1| at the last sample [rad] (NaN before any): a swing-up that ends
  // with it >= pi/2 fell (pole_fell). Not a metric of the table.
  double final_abs_e1 = std::numeric_limits<double>::quiet_NaN();
};

// Whether the pole is lost by the task's measure (the status "fell" of a run
// that lasted its duration): track and balance, when |e1| >= pi/2 anywhere
// in the tail (t >= duration / 2: the pole was not held, whatever happened
// while catching it; a run that starts far from its reference and
// converges is not a fall); a swing-up, when it does not end upright
// (final |e1| >= pi/2).
[[nodiscard]] bool pole_fell(Task task, const Metrics& metrics);

// What the metrics need to know of the run besides its rows.
struct MetricsSetup {
  double duration = 10.0;          // planned run length [s] (tail = t >= duration / 2)
  double settle_band = 0.02;       // [rad]
  Task task = Task::kTrack;
  double track_half_length = 0.0;  // [m]; 0 = endless: no track margin
  std::optional<std::size_t> delta_hat;  // the column of a controller signal "delta_hat", if any
};

// The same metrics computed online, one finished row at a time, so a
// streaming rollout needs no whole trajectory (compute_metrics is this over
// every row). add(tr, k, t_next) takes row k of `tr` together with the time
// of the next sample (NaN for the last row: its period is 0); rows must
// arrive in order, every control period, before any decimation.
class MetricsAccumulator {
 public:
  explicit MetricsAccumulator(const MetricsSetup& setup);
  void add(const Trajectory& tr, std::size_t row, double t_next);
  [[nodiscard]] Metrics finish() const;

 private:
  MetricsSetup setup_;
  Metrics m_;
  std::size_t rows_ = 0;
  double t_first_ = 0.0;
  double t_last_ = 0.0;
  double u_previous_ = std::numeric_limits<double>::quiet_NaN();
  bool ever_outside_ = false;
  std::optional<double> settled_at_;  // t after the last row outside the band
  double tail_sq_ = 0.0;
  std::size_t tail_n_ = 0;
  double delta_sq_ = 0.0, lumped_sq_ = 0.0;
  std::size_t delta_n_ = 0, lumped_n_ = 0;
  double upright_time_ = 0.0;  // [s]
  double last_x_ = std::numeric_limits<double>::quiet_NaN();
};

// A run that stopped early has integrals over its shorter horizon only, and
// no tail metrics if it stopped before the tail. Non-finite u (the sample
// that stopped a run) is left out of the effort metrics. The end-stop
// metrics come from the plant, not the rows: the rollout adds them.
[[nodiscard]] Metrics compute_metrics(const Trajectory& trajectory, const MetricsSetup& setup);
// The same for a tracking task on an endless track.
[[nodiscard]] Metrics compute_metrics(const Trajectory& trajectory, double duration, double settle_band);

}  // namespace cartpole
