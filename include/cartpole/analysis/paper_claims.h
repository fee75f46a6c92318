#pragma once
// The paper's claims (abstract and Section IV) as tests on two runs of the
// same scenario and plant, AFTSMC-DO (proposed) against AFOTVSMC (baseline):
//
//   faster convergence            settling_time   proposed < baseline
//   lower steady-state error      rms_e1_tail     proposed < baseline
//   better tracking under Delta   iae             proposed < baseline
//   lower control effort          u_energy, u_total_variation and max_abs_u:
//                                 none higher, at least one lower
//   accurate Delta estimation     RMS(Delta - Delta_hat) <= kFloorFactor * floor
//                                 where Delta holds the rand(1) term of (33),
//                                 else <= kEstimationRatio * RMS(Delta)
//
// Two values within kTieTolerance (relative) of each other are a tie, not a
// win: the verdict is "tie". Two runs that never settled tie on the settling
// time.
//
// The estimation test uses the lumped uncertainty (lumped_delta_rms_error,
// against delta_lumped: what the nominal model misses, model error included,
// the quantity the observer (16) estimates) where the summary has it, else
// delta_rms_error against the injected Delta of (33). The floor is the
// standard deviation of the held rand(1) term, rand_scale / sqrt(12): no
// causal observer can predict it, so an error near the floor is as accurate
// as estimation gets; the evidence prints error / floor.
//
// A run that did not finish ("diverged", "track_limit") loses every
// comparison (when both did not finish, the claim is not decidable); a
// settling time of none (never settled) counts as infinite.

#include <optional>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "cartpole/scenario/scenario.h"
#include "cartpole/sim/metric_table.h"

namespace cartpole::analysis {

// delta_rms_error at most this fraction of RMS(Delta): at least 96 % of the
// disturbance's mean-square removed by the estimate.
inline constexpr double kEstimationRatio = 0.2;
// Accurate estimation where Delta has an unpredictable part: the error at
// most this multiple of that part's standard deviation.
inline constexpr double kFloorFactor = 1.5;
// |a - b| <= kTieTolerance max(|a|, |b|) + kTieAbsolute: a tie.
inline constexpr double kTieTolerance = 0.05;
inline constexpr double kTieAbsolute = 1e-12;

struct ClaimInput {
  RecordedMetrics proposed;        // AFTSMC-DO's metrics
  std::string proposed_status;  // "ok", "diverged"
  RecordedMetrics baseline;        // AFOTVSMC's metrics
  std::string baseline_status;
  MetricId estimation = MetricId::kDeltaRmsError;  // or kLumpedDeltaRmsError (estimation_metric)
  std::optional<double> disturbance_rms;   // RMS of what that key compares against, t >= 1 s [rad/s^2]
  std::optional<double> estimation_floor;  // std of the unpredictable part of Delta [rad/s^2]
};

struct ClaimVerdict {
  std::string claim;                // "faster convergence"
  std::string measure;              // "settling time"
  std::optional<bool> reproduced;   // empty: a tie or not decidable from these runs
  std::string evidence;             // the numbers
  bool tie = false;                 // the two runs are equal within kTieTolerance
  // AFTSMC-DO's relative advantage on the measure, (baseline - proposed) /
  // max(|baseline|, |proposed|): > 0 better, -1 / +1 when only one run has a
  // finite value; for effort the least of its three measures; for
  // estimation 1 - error / criterion. Empty when not decidable.
  std::optional<double> margin;
};

[[nodiscard]] std::vector<ClaimVerdict> evaluate_paper_claims(const ClaimInput& input);

// The estimation test's metric for a proposed run's summary metrics: the
// lumped error where it has one, else the error against the injected Delta.
[[nodiscard]] MetricId estimation_metric(const RecordedMetrics& proposed_metrics);

// The estimation floor of a scenario (its resolved TOML): rand_scale /
// sqrt(12) for the paper's disturbance (33), else empty.
[[nodiscard]] std::optional<double> estimation_floor(const toml::table* scenario);
// The same of a scenario in memory.
[[nodiscard]] std::optional<double> estimation_floor(const Scenario& scenario);

// Equal within the tolerance (both infinite: equal).
[[nodiscard]] bool is_tie(double a, double b);
// The relative tolerance as text, "5 %".
[[nodiscard]] std::string tolerance_text();
// "reproduced", "not reproduced", "tie" or "not decidable".
[[nodiscard]] std::string verdict_word(const ClaimVerdict& verdict);

}  // namespace cartpole::analysis
