#pragma once
// Identification of a rig's truth from recordings: the named real-valued
// scenario keys (truth.*, actuator.*) that minimise the k-step prediction
// error (app/prediction.h), by nonlinear least squares (Ceres Solver,
// Levenberg-Marquardt), each key within its schema range.
//
// Residuals: for every window of every fitting recording and every fitted
// horizon, the theta error over the prior's pooled theta RMSE at that
// horizon and the x error over the prior's x RMSE, so each horizon and
// each of theta and x weigh alike. The Jacobian is by central differences
// (one-sided at a bound), its columns computed in parallel over the
// recordings; every evaluation is summed in a fixed order, so a fit is the
// same for any --jobs.
//
// What the data cannot separate: a force gain and the masses (and the
// viscous frictions) scale together: multiplying actuator.gain, the masses
// and the frictions by one factor leaves every trajectory unchanged. The
// fit reports the rank of the scaled Jacobian, its condition number, and
// every pair of keys whose estimated correlation exceeds 0.95.

#include <atomic>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "cartpole/analysis/prediction_study.h"
#include "cartpole/app/run_plan.h"
#include "cartpole/scenario/real_key.h"
#include "cartpole/scenario/scenario.h"
#include "cartpole/sim/recording.h"

namespace cartpole::analysis {

struct IdentifySpec {
  RunPlan plan;                   // compiled; sim.plant is the plant fitted, every
                                  // evaluation a variant of it (no file read)
  std::vector<std::string> keys;  // real-valued scenario keys
  std::vector<double> horizons;   // fitted horizons [s], increasing
  std::size_t stride = 5;
  unsigned jobs = 1;
  int max_iterations = 50;
  bool progress = true;           // a line per iteration on stderr
  // Polled at every iteration's end: once set, the fit stops there with the
  // best values so far (IdentifyResult::interrupted). Null: never.
  const std::atomic<bool>* stop = nullptr;
};

struct FittedKey {
  RealKey prior;
  double fitted = 0.0;
  double std_error = 0.0;  // from the Gauss-Newton covariance; NaN where not identifiable
};

struct IdentifyIteration {
  int iteration = 0;
  double cost = 0.0;  // 1/2 sum of squared residuals
  double seconds = 0.0;
};

struct IdentifyResult {
  Scenario fitted;  // the scenario with the fitted values
  std::vector<FittedKey> keys;
  std::vector<IdentifyIteration> iterations;
  std::vector<std::vector<double>> correlation;  // keys x keys
  int rank = 0;                  // of the column-scaled Jacobian
  double condition = 0.0;        // its largest over its smallest singular value
  std::vector<double> weakest;   // the right singular vector of the smallest singular value
  std::string termination;       // Ceres' message
  double initial_cost = 0.0;
  double final_cost = 0.0;
  std::size_t residuals = 0;
  // Predictions of every fitting recording the fit made (1 + 2p per
  // Jacobian, 1 per trial step), before the covariance's final Jacobian.
  std::size_t predictions = 0;
  double seconds = 0.0;
  // Stopped by spec.stop: `keys` hold the last accepted iterate and no
  // standard error, rank or correlation is computed (an extra Jacobian).
  bool interrupted = false;
};

// Checks the keys (real-valued, distinct, finite priors inside their ranges);
// throws InputError naming --fit.
void check_fit_keys(const Scenario& scenario, const std::vector<std::string>& keys);
[[nodiscard]] IdentifyResult identify(const IdentifySpec& spec, const std::vector<Recording>& recordings);

// Pairs of keys with |correlation| > 0.95, and a note on the rank.
[[nodiscard]] std::vector<std::string> identifiability_notes(const IdentifyResult& result);
[[nodiscard]] nlohmann::ordered_json identify_json(const IdentifyResult& result);

}  // namespace cartpole::analysis
