#include "cartpole/analysis/identification.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <set>

#include <Eigen/Dense>
#include <ceres/ceres.h>

#include "cartpole/analysis/parallel.h"
#include "cartpole/base/errors.h"
#include "cartpole/base/number_format.h"

namespace cartpole::analysis {

namespace {

// A residual where a prediction diverged (non-finite): as if it were off
// by this many prior RMSEs.
constexpr double kDivergedResidual = 10.0;
// Central-difference step, relative to the key's magnitude (its prior when
// the value is near 0).
constexpr double kRelativeStep = 1e-4;
// Singular values below this fraction of the largest count as zero.
constexpr double kRankTolerance = 1e-8;
constexpr double kStrongCorrelation = 0.95;

double lower_bound_of(const RealKey& k) {
  if (!std::isfinite(k.range.lo)) return -kInfinity;
  return k.range.lo_open ? k.range.lo + 1e-9 * std::max(1.0, std::abs(k.value)) : k.range.lo;
}
double upper_bound_of(const RealKey& k) {
  if (!std::isfinite(k.range.hi)) return kInfinity;
  return k.range.hi_open ? k.range.hi - 1e-9 * std::max(1.0, std::abs(k.value)) : k.range.hi;
}

// The k-step prediction residuals of the fitting recordings as one Ceres
// cost function of all the keys.
class PredictionCost final : public ceres::CostFunction {
 public:
  PredictionCost(const IdentifySpec& spec, const std::vector<Recording>& recordings,
                 std::vector<PredictionWindows> windows, std::vector<RealKey> keys, std::vector<double> theta_scale,
                 std::vector<double> x_scale)
      : spec_(spec), recordings_(recordings), windows_(std::move(windows)), keys_(std::move(keys)),
        theta_scale_(std::move(theta_scale)), x_scale_(std::move(x_scale)) {
    std::size_t n = 0;
    for (const PredictionWindows& w : windows_) {
      offsets_.push_back(n);
      n += 2 * w.end.size();
    }
    set_num_residuals(static_cast<int>(n));
    mutable_parameter_block_sizes()->push_back(static_cast<int>(keys_.size()));
  }

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const std::size_t p = keys_.size();
    const std::vector<double> x(parameters[0], parameters[0] + p);
    // The points to evaluate: x, then x + h_i e_i and x - h_i e_i (inside the bounds).
    std::vector<std::vector<double>> points{x};
    std::vector<double> spans;
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      for (std::size_t i = 0; i < p; ++i) {
        const double h = kRelativeStep * std::max(std::abs(x[i]), std::abs(keys_[i].value) > 0.0 ? std::abs(keys_[i].value) : 1.0);
        std::vector<double> up = x;
        std::vector<double> down = x;
        up[i] = std::min(x[i] + h, upper_bound_of(keys_[i]));
        down[i] = std::max(x[i] - h, lower_bound_of(keys_[i]));
        spans.push_back(up[i] - down[i]);
        points.push_back(up);
        points.push_back(down);
      }
    }
    const std::size_t n_rec = recordings_.size();
    std::vector<std::vector<double>> values(points.size(), std::vector<double>(num_residuals(), 0.0));
    std::vector<RunPlan> plans;
    for (const std::vector<double>& point : points) {
      Scenario s = spec_.plan.scenario;
      for (std::size_t i = 0; i < p; ++i) set_real_key(s, keys_[i].key, point[i]);
      try {
        plans.push_back(compile(spec_.plan, s, "identify"));
      } catch (const InputError&) {
        return false;  // a point that breaks a cross-key rule: Ceres shortens the step
      }
    }
    predictions_ += points.size();
    ProgressLine quiet("identify", points.size() * n_rec, false);
    run_parallel(
        points.size() * n_rec, spec_.jobs,
        [&](std::size_t item) {
          const std::size_t pt = item / n_rec;
          const std::size_t r = item % n_rec;
          const PredictionErrors e = Predictor(plans[pt]).errors(recordings_[r], windows_[r]);
          double* out = values[pt].data() + offsets_[r];
          const std::size_t nh = windows_[r].horizons;
          for (std::size_t k = 0; k < e.theta.size(); ++k) {
            const bool none = windows_[r].end[k] == kNoRow;
            const double rt = e.theta[k] / theta_scale_[k % nh];
            const double rx = e.x[k] / x_scale_[k % nh];
            out[2 * k] = none ? 0.0 : (std::isfinite(rt) ? rt : kDivergedResidual);
            out[2 * k + 1] = none ? 0.0 : (std::isfinite(rx) ? rx : kDivergedResidual);
          }
        },
        quiet);
    std::copy(values[0].begin(), values[0].end(), residuals);
    if (points.size() > 1) {
      const std::size_t m = static_cast<std::size_t>(num_residuals());
      for (std::size_t r = 0; r < m; ++r) {
        for (std::size_t i = 0; i < p; ++i) {
          jacobians[0][r * p + i] = spans[i] > 0.0 ? (values[1 + 2 * i][r] - values[2 + 2 * i][r]) / spans[i] : 0.0;
        }
      }
    }
    return true;
  }
  // Predictions of all the recordings made so far.
  [[nodiscard]] std::size_t predictions() const { return predictions_; }

 private:
  const IdentifySpec& spec_;
  const std::vector<Recording>& recordings_;
  std::vector<PredictionWindows> windows_;
  std::vector<RealKey> keys_;
  std::vector<double> theta_scale_;
  std::vector<double> x_scale_;
  std::vector<std::size_t> offsets_;
  mutable std::size_t predictions_ = 0;  // Ceres calls Evaluate from one thread
};

class ProgressCallback final : public ceres::IterationCallback {
 public:
  ProgressCallback(std::vector<IdentifyIteration>& log, bool print, const std::atomic<bool>* stop)
      : log_(log), print_(print), stop_(stop) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    log_.push_back({s.iteration, s.cost, s.cumulative_time_in_seconds});
    if (print_) {
      std::fprintf(stderr, "identify: iteration %d  cost %.6g  %s  %.1f s\n", s.iteration, s.cost,
                   s.step_is_successful ? "step taken" : "step refused", s.cumulative_time_in_seconds);
    }
    // Terminating "successfully" makes Ceres hand back the best iterate so far.
    return stopped() ? ceres::SOLVER_TERMINATE_SUCCESSFULLY : ceres::SOLVER_CONTINUE;
  }
  [[nodiscard]] bool stopped() const { return stop_ != nullptr && stop_->load(); }

 private:
  std::vector<IdentifyIteration>& log_;
  bool print_;
  const std::atomic<bool>* stop_;
};

}  // namespace

void check_fit_keys(const Scenario& scenario, const std::vector<std::string>& keys) {
  if (keys.empty()) throw InputError("--fit: allowed: one or more comma-separated real-valued keys");
  std::set<std::string> seen;
  for (const std::string& k : keys) {
    const RealKey key = find_real_key(scenario, k, "--fit");
    if (!seen.insert(k).second) throw InputError("--fit " + k + ": given twice");
    if (!std::isfinite(key.value) || !key.range.contains(key.value)) {
      throw InputError("--fit " + k + " = " + format_number(key.value) + ": the prior must be a finite number in " +
                       key.range.describe());
    }
  }
}

IdentifyResult identify(const IdentifySpec& spec, const std::vector<Recording>& recordings) {
  const auto start = std::chrono::steady_clock::now();
  IdentifyResult result;
  std::vector<RealKey> keys;
  for (const std::string& k : spec.keys) keys.push_back(find_real_key(spec.plan.scenario, k, "--fit"));

  // The prior's pooled RMSE per horizon scales the residuals.
  std::vector<PredictionWindows> windows;
  for (const Recording& r : recordings) windows.push_back(make_windows(r, spec.horizons, spec.stride));
  std::vector<PredictionErrors> prior(recordings.size());
  ProgressLine quiet("identify", recordings.size(), false);
  run_parallel(
      recordings.size(), spec.jobs,
      [&](std::size_t r) { prior[r] = Predictor(spec.plan).errors(recordings[r], windows[r]); },
      quiet);
  std::vector<const PredictionErrors*> all;
  for (const PredictionErrors& e : prior) all.push_back(&e);
  const HorizonRmse scale = pooled_rmse(all, spec.horizons.size());
  for (std::size_t h = 0; h < spec.horizons.size(); ++h) {
    if (!(scale.theta[h] > 0.0 && scale.x[h] > 0.0)) {
      throw InputError("identify: the prior predicts horizon " + format_number(spec.horizons[h]) +
                       " s of the recordings exactly or not at all (no window, or a diverged prediction); "
                       "nothing to fit");
    }
  }

  std::vector<double> x;
  for (const RealKey& k : keys) x.push_back(k.value);
  auto* cost = new PredictionCost(spec, recordings, windows, keys, scale.theta, scale.x);
  ceres::Problem problem;
  problem.AddResidualBlock(cost, nullptr, x.data());
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const int index = static_cast<int>(i);
    if (std::isfinite(lower_bound_of(keys[i]))) problem.SetParameterLowerBound(x.data(), index, lower_bound_of(keys[i]));
    if (std::isfinite(upper_bound_of(keys[i]))) problem.SetParameterUpperBound(x.data(), index, upper_bound_of(keys[i]));
  }
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.minimizer_type = ceres::TRUST_REGION;
  options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  options.max_num_iterations = spec.max_iterations;
  // No projected line search (Ceres' default on a bounded problem; the
  // bounds still hold, Ceres projects each step onto them): it evaluates the
  // gradient, i.e. a whole Jacobian of 1 + 2p predictions, at every trial
  // point, and on Bullet's noisy differences (an end-stop impact falls on a
  // whole step) its sufficient-decrease tests shrank the steps to nothing.
  // Without it a trial costs one prediction and a taken step one Jacobian.
  options.max_num_line_search_step_size_iterations = 0;
  options.num_threads = 1;  // the cost function parallelises itself, in a fixed order
  options.function_tolerance = 1e-7;
  options.parameter_tolerance = 1e-9;
  options.logging_type = ceres::SILENT;
  ProgressCallback callback(result.iterations, spec.progress, spec.stop);
  options.callbacks.push_back(&callback);
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  result.termination = summary.message;
  result.initial_cost = summary.initial_cost;
  result.final_cost = summary.final_cost;
  result.residuals = static_cast<std::size_t>(cost->num_residuals());
  result.predictions = cost->predictions();
  result.fitted = spec.plan.scenario;
  if (callback.stopped()) {
    result.interrupted = true;
    for (std::size_t i = 0; i < keys.size(); ++i) {
      set_real_key(result.fitted, keys[i].key, x[i]);
      result.keys.push_back({keys[i], x[i], std::nan("")});
    }
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
  }

  // The Gauss-Newton covariance at the optimum, from the column-scaled Jacobian.
  const std::size_t p = keys.size();
  const std::size_t m = result.residuals;
  std::vector<double> res(m);
  std::vector<double> jac(m * p);
  const double* params[] = {x.data()};
  double* jacs[] = {jac.data()};
  cost->Evaluate(params, res.data(), jacs);
  Eigen::MatrixXd J = Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
      jac.data(), static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(p));
  Eigen::VectorXd d = J.colwise().norm().transpose();
  for (Eigen::Index i = 0; i < d.size(); ++i) d[i] = d[i] > 0.0 ? d[i] : 1.0;
  const Eigen::MatrixXd Js = J * d.cwiseInverse().asDiagonal();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(Js, Eigen::ComputeThinV);
  const Eigen::VectorXd s = svd.singularValues();
  const double s_max = s.size() > 0 ? s[0] : 0.0;
  result.rank = 0;
  Eigen::VectorXd s_inv2 = Eigen::VectorXd::Zero(s.size());
  for (Eigen::Index i = 0; i < s.size(); ++i) {
    if (s[i] > kRankTolerance * s_max) {
      ++result.rank;
      s_inv2[i] = 1.0 / (s[i] * s[i]);
    }
  }
  result.condition = s[s.size() - 1] > 0.0 ? s_max / s[s.size() - 1] : kInfinity;
  const Eigen::MatrixXd V = svd.matrixV();
  for (Eigen::Index i = 0; i < V.rows(); ++i) result.weakest.push_back(V(i, V.cols() - 1));
  const double dof = m > p ? static_cast<double>(m - p) : 1.0;
  const double sigma2 = 2.0 * summary.final_cost / dof;
  const Eigen::MatrixXd cov_s = V * s_inv2.asDiagonal() * V.transpose() * sigma2;
  const Eigen::MatrixXd cov = d.cwiseInverse().asDiagonal() * cov_s * d.cwiseInverse().asDiagonal();

  result.correlation.assign(p, std::vector<double>(p, 0.0));
  for (std::size_t i = 0; i < p; ++i) {
    set_real_key(result.fitted, keys[i].key, x[i]);
    const auto ii = static_cast<Eigen::Index>(i);
    // A key with a share in a zero singular value's direction is not determined.
    bool determined = true;
    for (Eigen::Index k = result.rank; k < s.size(); ++k) determined = determined && std::abs(V(ii, k)) < 1e-3;
    result.keys.push_back({keys[i], x[i], determined ? std::sqrt(cov(ii, ii)) : std::nan("")});
    for (std::size_t j = 0; j < p; ++j) {
      const auto jj = static_cast<Eigen::Index>(j);
      const double denom = std::sqrt(cov(ii, ii) * cov(jj, jj));
      result.correlation[i][j] = denom > 0.0 ? cov(ii, jj) / denom : (i == j ? 1.0 : 0.0);
    }
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

std::vector<std::string> identifiability_notes(const IdentifyResult& r) {
  std::vector<std::string> notes;
  if (r.interrupted) return notes;  // no Jacobian at the last iterate
  const std::size_t p = r.keys.size();
  if (r.rank < static_cast<int>(p)) {
    std::string direction;
    for (std::size_t i = 0; i < p; ++i) {
      if (std::abs(r.weakest[i]) > 0.05) {
        direction += (direction.empty() ? "" : ", ") + r.keys[i].prior.key + format_printf(" %+.2f", r.weakest[i]);
      }
    }
    notes.push_back(format_printf("rank %d of %zu: the recordings do not separate these keys; moving them together "
                                  "along (%s) (relative to their scales) leaves the predictions unchanged",
                                  r.rank, p, direction.c_str()));
  }
  for (std::size_t i = 0; i < p; ++i) {
    for (std::size_t j = i + 1; j < p; ++j) {
      if (std::abs(r.correlation[i][j]) > kStrongCorrelation) {
        notes.push_back(r.keys[i].prior.key + " and " + r.keys[j].prior.key + " are correlated " +
                        format_printf("%+.3f", r.correlation[i][j]) +
                        ": the data constrain a combination of them better than either");
      }
    }
  }
  return notes;
}

nlohmann::ordered_json identify_json(const IdentifyResult& r) {
  nlohmann::ordered_json j;
  j["status"] = r.interrupted ? "interrupted" : "complete";
  nlohmann::ordered_json keys = nlohmann::ordered_json::array();
  for (const FittedKey& k : r.keys) {
    keys.push_back({{"key", k.prior.key},
                    {"unit", k.prior.unit},
                    {"allowed", k.prior.range.describe()},
                    {"prior", k.prior.value},
                    {"fitted", k.fitted},
                    {"std_error", std::isfinite(k.std_error) ? nlohmann::ordered_json(k.std_error) : nlohmann::ordered_json()}});
  }
  j["keys"] = keys;
  j["correlation"] = r.correlation;
  j["rank"] = r.rank;
  j["condition"] = std::isfinite(r.condition) ? nlohmann::ordered_json(r.condition) : nlohmann::ordered_json();
  j["identifiability"] = identifiability_notes(r);
  j["residuals"] = r.residuals;
  j["initial_cost"] = r.initial_cost;
  j["final_cost"] = r.final_cost;
  j["termination"] = r.termination;
  j["predictions"] = r.predictions;
  nlohmann::ordered_json its = nlohmann::ordered_json::array();
  for (const IdentifyIteration& i : r.iterations) its.push_back({{"iteration", i.iteration}, {"cost", i.cost}, {"seconds", i.seconds}});
  j["iterations"] = its;
  j["seconds"] = r.seconds;
  return j;
}

}  // namespace cartpole::analysis
