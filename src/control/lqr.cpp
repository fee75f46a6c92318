#include "cartpole/control/lqr.h"

#include <cmath>
#include <memory>
#include <numbers>

#include "cartpole/base/number_format.h"
#include "cartpole/control/riccati.h"
#include "cartpole/model/linearization.h"

namespace cartpole {

void describe_params(LqrParams& p, ParamVisitor& v) {
  v.real("q_x", p.q_x, kNonNegative, "1/m^2, Q = diag(q_x, q_x_dot, q_theta, q_theta_dot)");
  v.real("q_x_dot", p.q_x_dot, kNonNegative, "s^2/m^2, weight on x_dot^2 per period");
  v.real("q_theta", p.q_theta, kNonNegative, "1/rad^2, weight on (theta - theta_d)^2 per period");
  v.real("q_theta_dot", p.q_theta_dot, kNonNegative,
         "s^2/rad^2, weight on (theta_dot - theta_d_dot)^2 per period");
  v.real("r", p.r, kPositive, "1/N^2, R; u = u0 - K (z - z*), K from the DARE");
  v.real("x0", p.x0, kAnyReal, "m, cart set point");
  v.real("theta0", p.theta0, Range{-std::numbers::pi / 2, std::numbers::pi / 2, true, true},
         "rad, linearization angle");
  v.real("cart_viscous", p.cart_viscous, kNonNegative,
         "N s/m, the cart's viscous drag the design adds to the nominal model (force u - c x_dot); 0 = none");
}

LqrDesign design_lqr(const LqrParams& p, const NominalModel& model, double period) {
  const double u0 = -model.f(p.theta0, 0.0) / model.b(p.theta0);  // theta_ddot = 0
  const StateVector z_op(p.x0, 0.0, p.theta0, 0.0);
  LinearModel continuous = linearize(model, z_op, u0);
  continuous.A.col(1) -= p.cart_viscous * continuous.B;  // force u - c x_dot
  const LinearModel discrete = discretize_zoh(continuous, period);
  const Eigen::Matrix4d Q = Eigen::Vector4d(p.q_x, p.q_x_dot, p.q_theta, p.q_theta_dot).asDiagonal();
  const DareSolution s =
      solve_dare(discrete.A, discrete.B, Q, Eigen::MatrixXd::Constant(1, 1, p.r));
  return {s.K, s.P, u0, s.spectral_radius};
}

LqrController::LqrController(const LqrParams& params, const NominalModel& model, double period)
    : params_(params), model_(model), design_(design_lqr(params, model, period)) {}

void LqrController::reset(const Observation&, const ReferenceSample&) { cost_to_go_ = 0.0; }

double LqrController::update(const Observation& obs, const ReferenceSample& ref, double) {
  const bool has_cart = !std::isnan(obs.x) && !std::isnan(obs.x_dot);
  const Eigen::Vector4d error(has_cart ? obs.x - params_.x0 : 0.0, has_cart ? obs.x_dot : 0.0,
                              obs.theta - ref.value, obs.theta_dot - ref.rate);  // z - z*
  cost_to_go_ = error.dot(design_.P * error);
  return design_.u0 - design_.K.dot(error);
}

ControllerEntry lqr_entry() {
  ControllerEntry entry;
  entry.name = "lqr";
  entry.description = "discrete-time LQR on the nominal model linearized at (x0, theta0)";
  entry.params = ParamSet(LqrParams{});
  entry.signals.assign(LqrController::kSignals.begin(), LqrController::kSignals.end());
  entry.make = [](const ParamSet& params, const ControllerContext& context) {
    return std::make_unique<LqrController>(params.get<LqrParams>(), context.model,
                                           context.control_period);
  };
  entry.check = [](const ParamSet& params, const ControllerContext& context,
                   const std::string& prefix) {
    if (context.model.kind() == NominalKind::kDoubleIntegrator) {
      return prefix.substr(0, prefix.size() - 1) +
             " needs a nominal model with a cart: nominal.model = double-integrator has "
             "x_ddot = 0, so its cart states are uncontrollable";
    }
    const LqrParams& p = params.get<LqrParams>();
    if (!(p.r > 0.0)) return prefix + "r = " + format_number(p.r) + " must be > 0";
    if (!(std::abs(p.theta0) < std::numbers::pi / 2)) {
      return prefix + "theta0 = " + format_number(p.theta0) + " must be in (-pi/2, pi/2)";
    }
    try {
      (void)design_lqr(p, context.model, context.control_period);
    } catch (const RiccatiError& e) {
      return prefix + "q_x, q_x_dot, q_theta, q_theta_dot, r give no stabilizing gain: " +
             e.what();
    }
    return std::string();
  };
  return entry;
}

}  // namespace cartpole
