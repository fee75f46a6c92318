#include "cartpole/control/smc.h"

#include <cmath>
#include <memory>

#include "cartpole/base/number_format.h"
#include "cartpole/control/sliding_math.h"

namespace cartpole {

// Largest K T / phi check() accepts: the sampled layer s_k+1 = (1 - K T/phi) s_k
// then contracts by at least 1/2 per period without alternating.
constexpr double kMaxLayerGainPerPeriod = 0.5;

void describe_params(SmcParams& p, ParamVisitor& v) {
  v.real("lambda", p.lambda, kPositive, "1/s, s = e_dot + lambda e");
  v.real("k", p.k, kPositive, "rad/s^2, u = b^-1(-f + theta_d_ddot - lambda e_dot - k sat(s/phi))");
  v.real("phi", p.phi, kPositive, "rad/s, boundary layer of sat(s/phi)");
  v.real("b_floor", p.b_floor, kUnitOpen, "fraction of |b(0)|, |b| floor near |theta| = pi/2");
}

double smc_surface(const SmcParams& p, double e, double e_dot) { return e_dot + p.lambda * e; }

double smc_command(const SmcParams& p, double f, double b, double e, double e_dot,
                   double theta_d_ddot) {
  const double s = smc_surface(p, e, e_dot);
  return (-f + theta_d_ddot - p.lambda * e_dot - p.k * sat(s / p.phi)) / b;
}

SmcController::SmcController(const SmcParams& params, const NominalModel& model)
    : NominalController(model, params.b_floor), params_(params) {}

void SmcController::reset(const Observation&, const ReferenceSample&) {
  s_ = 0.0;
  clear_regularized();
}

double SmcController::update(const Observation& obs, const ReferenceSample& ref, double) {
  const double e = obs.theta - ref.value;
  const double e_dot = obs.theta_dot - ref.rate;
  const ModelInputs nominal = model_inputs(obs);  // f and the floored b of (32)
  const double f = nominal.f;
  const double b = nominal.b;
  s_ = smc_surface(params_, e, e_dot);
  return smc_command(params_, f, b, e, e_dot, ref.accel);
}

ControllerEntry smc_entry() {
  ControllerEntry entry;
  entry.name = "smc";
  entry.description = "first-order sliding mode, s = e_dot + lambda e, boundary layer phi";
  entry.params = ParamSet(SmcParams{});
  entry.signals.assign(SmcController::kSignals.begin(), SmcController::kSignals.end());
  entry.make = [](const ParamSet& params, const ControllerContext& context) {
    return std::make_unique<SmcController>(params.get<SmcParams>(), context.model);
  };
  entry.check = [](const ParamSet& params, const ControllerContext& context,
                   const std::string& prefix) {
    const SmcParams& p = params.get<SmcParams>();
    if (!(p.lambda > 0.0)) return prefix + "lambda = " + format_number(p.lambda) + " must be > 0";
    if (!(p.k > 0.0)) return prefix + "k = " + format_number(p.k) + " must be > 0";
    if (!(p.phi > 0.0)) return prefix + "phi = " + format_number(p.phi) + " must be > 0";
    const double layer_gain = p.k * context.control_period / p.phi;
    if (layer_gain > kMaxLayerGainPerPeriod) {
      return prefix + "k * sim.control_period / " + prefix + "phi = " + format_number(layer_gain) +
             " must be <= " + format_number(kMaxLayerGainPerPeriod) +
             " (the sampled boundary layer s_k+1 = (1 - k T/phi) s_k alternates above 1)";
    }
    return std::string();
  };
  return entry;
}

}  // namespace cartpole
