#pragma once
// Full-state discrete-time LQR on the nominal model linearized at an
// operating point (e.g. Franklin, Powell, Workman, "Digital Control of
// Dynamic Systems", 3rd ed., 1998, Sec. 9.3).
//
// Design (once, at construction): the 4-state nominal dynamics of
// linearization.h, z = (x, x_dot, theta, theta_dot), linearized at
//   z_op = (x0, 0, theta0, 0),  u0 = -f(theta0, 0) / b(theta0)
// (u0 holds theta_ddot = 0; it is 0 at upright), discretized by zero-order
// hold at the control period T, and
//   J = sum_k (z_k - z*)' Q (z_k - z*) + (u_k - u0)' R (u_k - u0),
//   Q = diag(q_x, q_x_dot, q_theta, q_theta_dot), R = r,
// solved by the DARE (riccati.h): K = (R + B_d' P B_d)^-1 B_d' P A_d.
// Q and R weight one period; scaling both by T (the sampled continuous cost)
// leaves K unchanged.
// A rig whose cart is dominated by drag (a DC motor's back-EMF through a
// belt, docs/truth.md) is designed for with cart_viscous = c: the model's
// cart force is u - c x_dot, so A's x_dot column gains -c B before the
// discretization (0, the default: the nominal model as it is).
//
// Control law:
//   z* = (x0, 0, theta_d, theta_d_dot)
//   u  = u0 - K (z - z*)
// i.e. it regulates the cart to x0 at rest and the pole to the reference
// value and rate, with the gains of the one linearization point. That is
// exact only near (z_op, u0): a reference theta_d far from theta0, or a
// moving one, is followed without feed-forward, and for theta0 != 0 the
// operating point is not an equilibrium (the cart accelerates at
// x_ddot(z_op, u0) != 0), so the default is upright, theta0 = 0.
// On plants without a cart (obs.x is NaN) the cart error is taken as zero:
// x = x0, x_dot = 0.
// The double-integrator nominal has no cart model (x_ddot = 0): its cart
// states are uncontrollable and the DARE has no stabilizing solution, so
// check() rejects it.

#include <array>
#include <string>
#include <string_view>

#include <Eigen/Core>

#include "cartpole/base/params.h"
#include "cartpole/control/controller.h"
#include "cartpole/control/controller_entry.h"
#include "cartpole/model/nominal_model.h"

namespace cartpole {

struct LqrParams {
  double q_x = 10.0;          // weight on (x - x0)^2 [1/m^2]
  double q_x_dot = 1.0;       // weight on x_dot^2 [s^2/m^2]
  double q_theta = 100.0;     // weight on (theta - theta_d)^2 [1/rad^2]
  double q_theta_dot = 1.0;   // weight on (theta_dot - theta_d_dot)^2 [s^2/rad^2]
  double r = 0.1;             // weight on (u - u0)^2 [1/N^2]
  double x0 = 0.0;            // cart set point and linearization x [m]
  double theta0 = 0.0;        // linearization angle [rad], |theta0| < pi/2
  double cart_viscous = 0.0;  // the cart's viscous drag the design adds to the nominal model [N s/m]
};

void describe_params(LqrParams& params, ParamVisitor& visitor);

// The gains and what they were computed from.
struct LqrDesign {
  Eigen::RowVector4d K;    // [N/m, N s/m, N/rad, N s/rad]
  Eigen::Matrix4d P;       // DARE solution (cost to go (z - z*)' P (z - z*))
  double u0;               // trim force at the operating point [N]
  double spectral_radius;  // of A_d - B_d K, < 1
};

// Linearizes, discretizes at `period` [s] and solves the DARE. Throws
// RiccatiError when no stabilizing gain exists.
[[nodiscard]] LqrDesign design_lqr(const LqrParams& params, const NominalModel& model,
                                   double period);

class LqrController final : public Controller {
 public:
  static constexpr std::array<SignalSpec, 1> kSignals{{
      {"cost_to_go", "1", "(z - z*)' P (z - z*) of the DARE solution P"},
  }};

  LqrController(const LqrParams& params, const NominalModel& model, double period);
  [[nodiscard]] std::string_view name() const override { return "lqr"; }
  void reset(const Observation& first, const ReferenceSample& reference) override;
  [[nodiscard]] double update(const Observation& obs, const ReferenceSample& reference,
                              double dt) override;
  [[nodiscard]] std::span<const SignalSpec> signals() const override { return kSignals; }
  void telemetry(std::span<double> values) const override { values[0] = cost_to_go_; }
  [[nodiscard]] const NominalModel* nominal_model() const override { return &model_; }
  [[nodiscard]] const LqrDesign& design() const { return design_; }

 private:
  LqrParams params_;
  NominalModel model_;
  LqrDesign design_;
  double cost_to_go_ = 0.0;
};

[[nodiscard]] ControllerEntry lqr_entry();

}  // namespace cartpole
