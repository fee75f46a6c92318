#include "cartpole/control/super_twisting.h"

#include <cassert>
#include <cmath>
#include <memory>

#include "cartpole/base/number_format.h"
#include "cartpole/control/sliding_math.h"

namespace cartpole {

void describe_params(SuperTwistingParams& p, ParamVisitor& v) {
  v.real("lambda", p.lambda, kPositive, "1/s, s = e_dot + lambda e");
  v.real("k1", p.k1, kPositive, "rad^1/2/s^3/2, v = -k1 |s|^1/2 sign(s) + w");
  v.real("k2", p.k2, kPositive, "rad/s^3, w_dot = -k2 sign(s); k2 > L = max |d Delta/dt|");
  v.real("b_floor", p.b_floor, kUnitOpen, "fraction of |b(0)|, |b| floor near |theta| = pi/2");
}

double super_twisting_command(const SuperTwistingParams& p, double f, double b, double e,
                              double e_dot, double theta_d_ddot, double w) {
  const double s = e_dot + p.lambda * e;
  const double v = -p.k1 * sig_pow(s, 0.5) + w;
  return (-f + theta_d_ddot - p.lambda * e_dot + v) / b;
}

SuperTwistingController::SuperTwistingController(const SuperTwistingParams& params,
                                                 const NominalModel& model)
    : NominalController(model, params.b_floor), params_(params) {}

void SuperTwistingController::reset(const Observation&, const ReferenceSample&) {
  w_ = 0.0;
  s_ = 0.0;
  w_used_ = 0.0;
  clear_regularized();
}

double SuperTwistingController::update(const Observation& obs, const ReferenceSample& ref,
                                       double dt) {
  assert(dt > 0.0);
  const double e = obs.theta - ref.value;
  const double e_dot = obs.theta_dot - ref.rate;
  const ModelInputs nominal = model_inputs(obs);  // f and the floored b of (32)
  const double f = nominal.f;
  const double b = nominal.b;
  s_ = e_dot + params_.lambda * e;
  w_used_ = w_;
  const double u = super_twisting_command(params_, f, b, e, e_dot, ref.accel, w_);
  w_ -= params_.k2 * sign(s_) * dt;  // w_dot = -k2 sign(s), forward Euler
  return u;
}

void SuperTwistingController::telemetry(std::span<double> values) const {
  values[0] = s_;
  values[1] = w_used_;
}

ControllerEntry super_twisting_entry() {
  ControllerEntry entry;
  entry.name = "super-twisting";
  entry.description = "Levant's super-twisting on s = e_dot + lambda e";
  entry.params = ParamSet(SuperTwistingParams{});
  entry.signals.assign(SuperTwistingController::kSignals.begin(),
                       SuperTwistingController::kSignals.end());
  entry.make = [](const ParamSet& params, const ControllerContext& context) {
    return std::make_unique<SuperTwistingController>(params.get<SuperTwistingParams>(),
                                                     context.model);
  };
  entry.check = [](const ParamSet& params, const ControllerContext&, const std::string& prefix) {
    const SuperTwistingParams& p = params.get<SuperTwistingParams>();
    if (!(p.lambda > 0.0)) return prefix + "lambda = " + format_number(p.lambda) + " must be > 0";
    if (!(p.k1 > 0.0)) return prefix + "k1 = " + format_number(p.k1) + " must be > 0";
    if (!(p.k2 > 0.0)) return prefix + "k2 = " + format_number(p.k2) + " must be > 0";
    return std::string();
  };
  return entry;
}

}  // namespace cartpole
