#include "cartpole/control/aftsmc_do.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cartpole/base/number_format.h"
#include "cartpole/control/sliding_math.h"

namespace cartpole {

double aftsmc_surface(const AftsmcDoParams& p, const TrackingError& e) {
  // (17) with e1^{p/q} read as sig^{p/q}(e1): q = 2 is not odd (paper-notes).
  return e.e2 + p.alpha1 * e.e1 + p.alpha2 * sig_pow(e.e1, p.p / p.q);
}

double aftsmc_surface_rate_terms(const AftsmcDoParams& p, const TrackingError& e) {
  // (18): d/dt sig^{p/q}(e1) = (p/q) |e1|^{(p-q)/q} e2.
  return p.alpha1 * e.e2 + p.alpha2 * (p.p / p.q) * std::pow(std::abs(e.e1), (p.p - p.q) / p.q) * e.e2;
}

double aftsmc_reaching_terms(const AftsmcDoParams& p, double s) {
  return p.k1 * sig_pow(s, p.gamma1) + p.k2 * sig_pow(s, p.gamma2);  // (19)
}

double aftsmc_command(const AftsmcDoParams& p, double f, double b, const TrackingError& e,
                      const ReferenceSample& ref, double sigma, double rho_hat, double delta_hat) {
  const double s = aftsmc_surface(p, e);
  const double switching = rho_hat * sat(sigma / p.delta);
  const double feed_forward = ref.accel - aftsmc_surface_rate_terms(p, e);
  if (p.law == AftsmcLaw::kPrinted) {
    const double u_s = feed_forward + aftsmc_reaching_terms(p, s);  // (22)
    return -(f + u_s + switching + delta_hat) / b;                  // (21)
  }
  const double u_s = feed_forward - aftsmc_reaching_terms(p, s);  // (22), corrected signs
  return (-f + u_s - switching - delta_hat) / b;                   // (21), corrected signs
}

double solve_sigma(double a, double rho_hat, double delta) {
  // Inside the boundary layer sigma = a delta / (delta + rho_hat), valid while
  // |a| <= delta + rho_hat; outside it sigma = a - rho_hat sign(a).
  if (std::abs(a) <= delta + rho_hat) return a * delta / (delta + rho_hat);
  return a - rho_hat * sign(a);
}

double adapt_rho_hat(const AftsmcDoParams& p, double rho_hat, double sigma, double period) {
  // (25) solved over the period with |sigma| held; written with expm1 so that
  // rho_hat never decreases by rounding.
  const double next =
      rho_hat - (p.rho_max - rho_hat) * std::expm1(-std::abs(sigma) * period / p.chi);
  return next < p.rho_max ? next : std::nextafter(p.rho_max, 0.0);
}

AftsmcDoController::AftsmcDoController(const AftsmcDoParams& params, const NominalModel& model)
    : NominalController(model, params.b_floor),
      params_(params),
      observer_(params.tau) {}

void AftsmcDoController::reset(const Observation& first, const ReferenceSample&) {
  observer_.reset(first.theta_dot);
  rho_hat_ = params_.rho_hat0;
  previous_delta_hat_ = 0.0;
  previous_s_ = 0.0;
  s_dot_hat_ = 0.0;
  has_previous_ = false;
  telemetry_.fill(std::numeric_limits<double>::quiet_NaN());
  clear_regularized();
}

double AftsmcDoController::update(const Observation& obs, const ReferenceSample& ref, double dt) {
  const TrackingError e{obs.theta - ref.value, obs.theta_dot - ref.rate};  // (2)
  const ModelInputs nominal = model_inputs(obs);  // f and the floored b of (32)
  const double f = nominal.f;
  const double b = nominal.b;
  const double delta_hat = observer_.estimate(obs.theta_dot);  // (16)

  const double s = aftsmc_surface(params_, e);
  const double sigma = params_.sigma_estimator == SigmaEstimator::kImplicit
                           ? implicit_sigma(f, b, e, ref, s, delta_hat, dt)
                           : lowpass_sigma(s, dt);
  const double u = aftsmc_command(params_, f, b, e, ref, sigma, rho_hat_, delta_hat);

  telemetry_ = {s, sigma, rho_hat_, delta_hat};
  observer_.advance(f + b * u, delta_hat, dt);
  rho_hat_ = adapt_rho_hat(params_, rho_hat_, sigma, dt);  // (25)
  previous_delta_hat_ = delta_hat;
  previous_s_ = s;
  has_previous_ = true;
  return u;
}

double AftsmcDoController::implicit_sigma(double f, double b, const TrackingError& e, const ReferenceSample& ref,
                                          double s, double delta_hat, double dt) const {
  // Estimated observer error Delta - Delta_hat. In continuous time the
  // observer gives Delta_tilde = tau Delta_hat_dot exactly; one backward
  // difference of Delta_hat over the last period is its causal estimate
  // (= mean measured x2_dot over that period minus the observer's prediction).
  const double delta_tilde = has_previous_ ? params_.tau * (delta_hat - previous_delta_hat_) / dt : 0.0;
  // sigma of (19), evaluated under the command it selects: with the
  // acceleration x2_dot = f + b u + Delta_hat + Delta_tilde and the switching
  // term entering as -rho_hat sat(sigma/delta), sigma = a - rho_hat sat(sigma/delta).
  const double u_without_switching = aftsmc_command(params_, f, b, e, ref, 0.0, 0.0, delta_hat);
  const double x2_dot_without_switching = f + b * u_without_switching + delta_hat + delta_tilde;
  const double a = x2_dot_without_switching - ref.accel + aftsmc_surface_rate_terms(params_, e) +
                   aftsmc_reaching_terms(params_, s);
  return solve_sigma(a, rho_hat_, params_.delta);
}

double AftsmcDoController::lowpass_sigma(double s, double dt) {
  // (19) with s_dot from the measured surface: a backward difference through
  // a first-order low-pass (backward Euler), 0 before there is a difference.
  if (has_previous_) s_dot_hat_ += dt / (params_.sigma_tau + dt) * ((s - previous_s_) / dt - s_dot_hat_);
  return s_dot_hat_ + aftsmc_reaching_terms(params_, s);
}

void AftsmcDoController::telemetry(std::span<double> values) const {
  std::copy(telemetry_.begin(), telemetry_.end(), values.begin());
}

void describe_params(AftsmcDoParams& p, ParamVisitor& v) {
  v.real("alpha1", p.alpha1, kPositive, "1/s (17)");
  v.real("alpha2", p.alpha2, kPositive, "(17)");
  v.real("p", p.p, kPositive, "(17), p > q");
  v.real("q", p.q, kPositive, "(17), q < p");
  v.real("k1", p.k1, kPositive, "(19)");
  v.real("k2", p.k2, kPositive, "(19)");
  v.real("gamma1", p.gamma1, kUnitOpen, "(19)");
  v.real("gamma2", p.gamma2, kAboveOne, "(19)");
  v.real("tau", p.tau, kPositive, "s (16)");
  v.real("delta", p.delta, kPositive, "rad/s^2 (21)");
  v.real("rho_max", p.rho_max, kPositive, "rad/s^2 (23)");
  v.real("chi", p.chi, kPositive, "(25)");
  v.real("rho_hat0", p.rho_hat0, kNonNegative, "rad/s^2, < rho_max");
  v.real("b_floor", p.b_floor, kUnitOpen, "fraction of |b(0)|");
  visit_choice(v, "law", p.law, {"corrected", "printed"});
  visit_choice(v, "sigma_estimator", p.sigma_estimator, {"implicit", "lowpass"});
  v.real("sigma_tau", p.sigma_tau, kPositive, "s, lowpass sigma estimator's time constant");
}

ControllerEntry aftsmc_do_entry() {
  ControllerEntry e;
  e.name = "aftsmc-do";
  e.description = "the paper's adaptive fixed-time terminal SMC with a disturbance observer (Section III)";
  e.params = ParamSet(AftsmcDoParams{});
  e.signals.assign(AftsmcDoController::kSignals.begin(), AftsmcDoController::kSignals.end());
  e.make = [](const ParamSet& p, const ControllerContext& c) -> std::unique_ptr<Controller> {
    return std::make_unique<AftsmcDoController>(p.get<AftsmcDoParams>(), c.model);
  };
  e.check = [](const ParamSet& params, const ControllerContext& c, const std::string& prefix) {
    const AftsmcDoParams& a = params.get<AftsmcDoParams>();
    if (!(a.p > a.q)) {
      return prefix + "p = " + format_toml_float(a.p) + " must exceed " + prefix + "q = " +
             format_toml_float(a.q) + " (17)";
    }
    if (!(a.rho_hat0 < a.rho_max)) {
      return prefix + "rho_hat0 = " + format_toml_float(a.rho_hat0) + " must be below " + prefix +
             "rho_max = " + format_toml_float(a.rho_max) + " (23)";
    }
    if (!(a.tau > 0.5 * c.control_period)) {
      return prefix + "tau = " + format_toml_float(a.tau) + " must exceed sim.control_period / 2 = " +
             format_toml_float(0.5 * c.control_period) + " for the discrete observer to be stable";
    }
    return std::string();
  };
  return e;
}

}  // namespace cartpole
