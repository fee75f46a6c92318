#pragma once
// Performance metrics of one rollout, computed from its trajectory with
// e1 = theta - theta_ref and the sample period T (left-rectangle integrals).
//
//   iae  = sum |e1| T          ise  = sum e1^2 T        itae = sum t |e1| T
//   settling_time: the first time after which |e1| stays below settle_band
//   tail = the last half of the run: rms_e1_tail, max_abs_e1_tail
//   max_abs_u, u_energy = sum u^2 T, u_total_variation = sum |u_k - u_k-1|
//   delta_rms_error: RMS of Delta - Delta_hat over t >= 1 s, for controllers
//   exporting a "delta_hat" signal (an observer's estimate),
//   lumped_delta_rms_error: the same against delta_lumped, the uncertainty
//   the observer actually faces (model error included)

#include <limits>
#include <optional>

#include "cartpole/sim/trajectory.h"

namespace cartpole {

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
};

// `duration` [s] is the planned run length (tail = t >= duration / 2). A run
// that stopped early has integrals over its shorter horizon only, and no
// tail metrics if it stopped before the tail. Non-finite u (the sample that
// stopped a run) is left out of the effort metrics.
[[nodiscard]] Metrics compute_metrics(const Trajectory& trajectory, double duration,
                                      double settle_band);

}  // namespace cartpole
