#include "cartpole/control/afotvsmc.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cartpole/control/sliding_math.h"

namespace cartpole {

Lambda afotvsmc_lambda(double t, double t_f, double e1_0, double e2_0) {
  if (t >= t_f) return {};  // (4): zero after t_f
  const double A = -e1_0;
  const double B = 3.0 * A - t_f * e2_0;
  const double r = t / t_f;
  const double m = 1.0 - r;
  const double g = m * m * m * (A + B * r);
  const double g1 = -3.0 * m * m * (A + B * r) + B * m * m * m;
  const double g2 = 6.0 * m * (A + B * r) - 6.0 * B * m * m;
  return {g, g1 / t_f, g2 / (t_f * t_f)};
}

AfotvsmcController::AfotvsmcController(const AfotvsmcParams& params, const NominalModel& model)
    : NominalController(model, params.b_floor), params_(params) {}

void AfotvsmcController::reset(const Observation& first, const ReferenceSample& reference) {
  t0_ = first.t;
  e1_0_ = first.theta - reference.value;
  e2_0_ = first.theta_dot - reference.rate;
  u_sw_ = 0.0;
  rho_hat_ = params_.rho_hat0;
  has_previous_ = false;
  telemetry_.fill(std::numeric_limits<double>::quiet_NaN());
  clear_regularized();
}

double AfotvsmcController::update(const Observation& obs, const ReferenceSample& ref, double dt) {
  const double e1 = obs.theta - ref.value;  // (2)
  const double e2 = obs.theta_dot - ref.rate;
  const Lambda lambda = afotvsmc_lambda(obs.t - t0_, params_.t_f, e1_0_, e2_0_);
  const double s = e2 + lambda.rate + params_.k * (e1 + lambda.value);  // (3)
  const double atan_s = std::atan(s);
  const double reaching = (1.0 + s * s) * (params_.c1 * atan_s +
                                           params_.c2 * sig_pow(atan_s, params_.eta));  // (5)

  // x2_dot over the last period: backward difference of the measurement; at
  // the first sample the model's prediction with u = 0.
  const ModelInputs nominal = model_inputs(obs);  // f and the floored b of (32)
  const double x2_dot = has_previous_ ? (obs.theta_dot - previous_theta_dot_) / dt : nominal.f;
  const double s_dot = x2_dot - ref.accel + lambda.accel + params_.k * (e2 + lambda.rate);
  const double sigma = s_dot + reaching;  // (5)

  const double f = nominal.f;
  const double b = nominal.b;
  const double u_eq =
      f + lambda.accel + params_.k * (e2 + lambda.rate) - ref.accel + reaching;  // (7)
  telemetry_ = {s, sigma, rho_hat_};

  u_sw_ += dt * (params_.a + rho_hat_) * sign(sigma);                  // (8)
  if (std::abs(sigma) > params_.nu) rho_hat_ += dt * std::abs(sigma) / params_.chi;  // (9)
  const double u = -(u_eq + u_sw_) / b;                                 // (6)
  previous_theta_dot_ = obs.theta_dot;
  has_previous_ = true;
  return u;
}

void AfotvsmcController::telemetry(std::span<double> values) const {
  std::copy(telemetry_.begin(), telemetry_.end(), values.begin());
}

void describe_params(AfotvsmcParams& p, ParamVisitor& v) {
  v.real("k", p.k, kPositive, "1/s (3)");
  v.real("c1", p.c1, kPositive, "(5)");
  v.real("c2", p.c2, kPositive, "(5)");
  v.real("eta", p.eta, kUnitOpen, "(5)");
  v.real("a", p.a, kNonNegative, "(8)");
  v.real("chi", p.chi, kPositive, "(9)");
  v.real("nu", p.nu, kNonNegative, "(9)");
  v.real("t_f", p.t_f, kPositive, "s (4)");
  v.real("rho_hat0", p.rho_hat0, kNonNegative, "(9)");
  v.real("b_floor", p.b_floor, kUnitOpen, "fraction of |b(0)|");
}

ControllerEntry afotvsmc_entry() {
  ControllerEntry e;
  e.name = "afotvsmc";
  e.description = "the paper's baseline: adaptive full-order time-varying SMC (Section II, after [22])";
  e.params = ParamSet(AfotvsmcParams{});
  e.signals.assign(AfotvsmcController::kSignals.begin(), AfotvsmcController::kSignals.end());
  e.make = [](const ParamSet& p, const ControllerContext& c) -> std::unique_ptr<Controller> {
    return std::make_unique<AfotvsmcController>(p.get<AfotvsmcParams>(), c.model);
  };
  return e;
}

}  // namespace cartpole
