#include "cartpole/control/pid.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <memory>

#include "cartpole/base/number_format.h"
#include "cartpole/control/sliding_math.h"

namespace cartpole {

void describe_params(PidParams& p, ParamVisitor& v) {
  v.real("kp", p.kp, kPositive, "1/s^2, u = b^-1(-f + theta_d_ddot - kp e - kd e_dot - ki int e)");
  v.real("ki", p.ki, kNonNegative, "1/s^3, integral gain, ki < kp kd");
  v.real("kd", p.kd, kPositive, "1/s, derivative gain on e_dot = theta_dot - theta_d_dot");
  v.real("integral_band", p.integral_band, kNonNegative,
         "rad, I integrates only while |e| < integral_band; 0 = always");
  v.real("u_limit", p.u_limit, kNonNegative, "N, |u| <= u_limit with conditional integration; 0 = none");
  v.real("kx", p.kx, kNonNegative, "rad/m, theta_d' = theta_d + kx x + kx_dot x_dot; 0 = off");
  v.real("kx_dot", p.kx_dot, kNonNegative, "rad s/m, outer cart loop on x_dot; 0 = off");
  v.real("shift_limit", p.shift_limit, Range{0.0, 0.5, true, false},
         "rad, |theta_d' - theta_d| <= shift_limit");
  v.real("b_floor", p.b_floor, kUnitOpen, "fraction of |b(0)|, |b| floor near |theta| = pi/2");
}

double pid_command(const PidParams& p, double f, double b, double e, double e_dot,
                   double theta_d_ddot, double integral) {
  return (-f + theta_d_ddot - p.kp * e - p.kd * e_dot - p.ki * integral) / b;
}

PidController::PidController(const PidParams& params, const NominalModel& model)
    : NominalController(model, params.b_floor), params_(params) {}

void PidController::reset(const Observation&, const ReferenceSample&) {
  integral_ = 0.0;
  integral_used_ = 0.0;
  theta_shift_ = 0.0;
  clear_regularized();
}

double PidController::update(const Observation& obs, const ReferenceSample& ref, double dt) {
  assert(dt > 0.0);
  const bool has_cart = !std::isnan(obs.x) && !std::isnan(obs.x_dot);
  theta_shift_ = has_cart ? std::clamp(params_.kx * obs.x + params_.kx_dot * obs.x_dot,
                                       -params_.shift_limit, params_.shift_limit)
                          : 0.0;
  const double e = obs.theta - (ref.value + theta_shift_);
  const double e_dot = obs.theta_dot - ref.rate;
  const ModelInputs nominal = model_inputs(obs);  // f and the floored b of (32)
  const double f = nominal.f;
  const double b = nominal.b;
  double u = pid_command(params_, f, b, e, e_dot, ref.accel, integral_);
  integral_used_ = integral_;

  const bool limited = params_.u_limit > 0.0 && std::abs(u) > params_.u_limit;
  if (limited) u = std::clamp(u, -params_.u_limit, params_.u_limit);
  const bool large_error = params_.integral_band > 0.0 && std::abs(e) >= params_.integral_band;
  const bool winds_up = limited && (-params_.ki * e / b) * u > 0.0;
  if (!large_error && !winds_up) integral_ += e * dt;
  return u;
}

void PidController::telemetry(std::span<double> values) const {
  values[0] = integral_used_;
  values[1] = theta_shift_;
}

ControllerEntry pid_entry() {
  ControllerEntry entry;
  entry.name = "pid";
  entry.description = "computed-torque PID on theta with nominal feed-forward, optional cart loop";
  entry.params = ParamSet(PidParams{});
  entry.signals.assign(PidController::kSignals.begin(), PidController::kSignals.end());
  entry.make = [](const ParamSet& params, const ControllerContext& context) {
    return std::make_unique<PidController>(params.get<PidParams>(), context.model);
  };
  entry.check = [](const ParamSet& params, const ControllerContext&, const std::string& prefix) {
    const PidParams& p = params.get<PidParams>();
    if (!(p.kp > 0.0)) return prefix + "kp = " + format_number(p.kp) + " must be > 0";
    if (!(p.kd > 0.0)) return prefix + "kd = " + format_number(p.kd) + " must be > 0";
    if (!(p.ki >= 0.0 && p.ki < p.kp * p.kd)) {
      return prefix + "ki = " + format_number(p.ki) + " must be in [0, " + prefix + "kp * " +
             prefix + "kd = " + format_number(p.kp * p.kd) +
             ") (Routh-Hurwitz for e''' + kd e'' + kp e' + ki e = 0)";
    }
    if (p.kx > 0.0 && !(p.kx_dot > 0.0)) {
      return prefix + "kx_dot = " + format_number(p.kx_dot) + " must be > 0 when " + prefix +
             "kx > 0 (x_ddot ~ -g (kx x + kx_dot x_dot) needs damping)";
    }
    return std::string();
  };
  return entry;
}

}  // namespace cartpole
