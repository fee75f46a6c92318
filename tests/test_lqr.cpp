// LQR: the design against the DARE, the trim force and the command by hand,
// the entry, and holding the pole up on a plant with a 30% heavier pole.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "analytic_closed_loop.h"
#include "cartpole/control/lqr.h"
#include "cartpole/control/riccati.h"
#include "cartpole/model/linearization.h"
#include "param_keys.h"

namespace cartpole {
namespace {

TEST(Lqr, DesignSolvesTheDareOfTheDiscretizedUprightModel) {
  const NominalModel model(NominalKind::kExact, CartPoleParams{});
  const LqrParams p;
  const LqrDesign d = design_lqr(p, model, 1e-3);
  const LinearModel discrete = discretize_zoh(linearize(model, StateVector::Zero(), 0.0), 1e-3);
  const Eigen::MatrixXd Q = Eigen::Vector4d(10.0, 1.0, 100.0, 1.0).asDiagonal();
  const Eigen::MatrixXd R = Eigen::MatrixXd::Constant(1, 1, 0.1);
  const Eigen::MatrixXd P = d.P;
  EXPECT_LT(dare_residual(discrete.A, discrete.B, Q, R, P).cwiseAbs().maxCoeff(), 1e-8 * P.norm());
  EXPECT_LT((dare_gain(discrete.A, discrete.B, R, P) - Eigen::MatrixXd(d.K)).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT(d.spectral_radius, 1.0);
  EXPECT_EQ(d.u0, 0.0);
  // Sign structure with this convention: a pole leaning to theta > 0 (tip
  // toward -x) is caught by pushing the cart toward -x, under the tip:
  // u = -K_theta theta < 0, K_theta > 0.
  EXPECT_GT(d.K(2), 0.0);
  std::printf("K = [%.4f, %.4f, %.4f, %.4f], spectral radius %.6f\n", d.K(0), d.K(1), d.K(2), d.K(3),
              d.spectral_radius);
}

TEST(Lqr, TrimForceHoldsTheLinearizationAngle) {
  // theta_ddot = 0 at (theta0, 0): u0 = -f/b = -g sin/cos = -g tan(theta0)
  // for the paper's b, and -(m_c + m_p) g tan(theta0) for the exact gain.
  LqrParams p;
  p.theta0 = 0.1;
  const CartPoleParams params;
  EXPECT_NEAR(design_lqr(p, NominalModel(NominalKind::kPaper, params), 1e-3).u0,
              -9.81 * std::tan(0.1), 1e-12);
  EXPECT_NEAR(design_lqr(p, NominalModel(NominalKind::kExact, params), 1e-3).u0,
              -1.1 * 9.81 * std::tan(0.1), 1e-12);
}

TEST(Lqr, CommandIsMinusKTimesTheErrorFromTheTarget) {
  LqrParams p;
  p.x0 = 0.25;
  const NominalModel model(NominalKind::kExact, CartPoleParams{});
  LqrController lqr(p, model, 1e-3);
  const Eigen::RowVector4d K = lqr.design().K;
  const Observation obs{0.0, 0.35, -0.2, 0.05, 0.3};
  const ReferenceSample ref{0.01, 0.02, 0.0};
  lqr.reset(obs, ref);
  // z - z* = (0.35 - 0.25, -0.2 - 0, 0.05 - 0.01, 0.3 - 0.02).
  const Eigen::Vector4d error(0.1, -0.2, 0.04, 0.28);
  EXPECT_NEAR(lqr.update(obs, ref, 1e-3), -K.dot(error), 1e-12);
  std::vector<double> cost(1);
  lqr.telemetry(cost);
  EXPECT_NEAR(cost[0], error.dot(lqr.design().P * error), 1e-12);
  // Without a cart the cart error is zero.
  const Observation no_cart{0.0, NAN, NAN, 0.05, 0.3};
  EXPECT_NEAR(lqr.update(no_cart, ref, 1e-3), -K(2) * 0.04 - K(3) * 0.28, 1e-12);
}

TEST(Lqr, HoldsThePoleUpWithA30PercentHeavierPole) {
  // Truth m_p = 0.13 kg, nominal 0.1 kg; theta(0) = 0.2 rad; no disturbance
  // (a constant Delta cannot be held without the cart running away).
  for (NominalKind kind : {NominalKind::kExact, NominalKind::kPaper}) {
    test::LoopSetup s;
    s.truth.pole_mass = 0.13;
    s.initial.theta = 0.2;
    s.reference = constant_reference_entry();
  s.reference_params = ParamSet(ConstantReferenceParams{});
    s.disturbance = zero_disturbance_entry();
  s.disturbance_params = ParamSet{};
    s.band = 1e-3;
    LqrController lqr(LqrParams{}, NominalModel(kind, CartPoleParams{}), s.period);
    const test::LoopOutcome o = test::run_loop(s, lqr);
    std::printf("lqr, %s nominal: |theta| < 1e-3 after %.3f s, max |x| %.3f m, tail |theta| %.2e rad, "
                "final x %.2e m, max |u| %.1f N\n",
                std::string(to_string(kind)).c_str(), o.settling_time, o.max_abs_x, o.max_abs_theta_tail,
                o.final_x, o.max_abs_u);
    ASSERT_TRUE(o.finite);
    EXPECT_LT(o.max_abs_x, 0.3);  // required < 0.5 m on a 1 m half-length track
    EXPECT_LT(o.max_abs_theta_tail, 3e-4);  // t >= 5 s; required < 1e-3
    EXPECT_LT(o.settling_time, 4.5);
    EXPECT_LT(std::abs(o.final_x), 1e-3);
  }
}

// The SensorsINI rig (docs/truth.md): its body, its 50 Hz loop, and the
// fitted cart drag of 12 N s/m, with the force u - c x_dot.
double rig_closed_loop_radius(double design_drag) {
  const CartPoleParams body{0.23, 0.087, 0.395, 9.81};
  const NominalModel model(NominalKind::kExact, body);
  constexpr double kPeriod = 0.02;
  constexpr double kDrag = 12.0;
  LqrParams p;
  p.cart_viscous = design_drag;
  const LqrDesign d = design_lqr(p, model, kPeriod);
  LinearModel rig = linearize(model, StateVector::Zero(), 0.0);
  rig.A.col(1) -= kDrag * rig.B;
  const LinearModel discrete = discretize_zoh(rig, kPeriod);
  const Eigen::Matrix4d closed = discrete.A - discrete.B * d.K;
  return closed.eigenvalues().cwiseAbs().maxCoeff();
}

TEST(Lqr, OnlyTheDesignWithTheCartDragHoldsADragDominatedRig) {
  // Designed with the rig's drag, the gain is the DARE's for that plant:
  // its closed loop has the design's spectral radius, < 1.
  const double aware = rig_closed_loop_radius(12.0);
  const double nominal = rig_closed_loop_radius(0.0);
  std::printf("closed-loop spectral radius on the rig: designed with its drag %.4f, without %.4f\n", aware, nominal);
  EXPECT_LT(aware, 1.0);
  LqrParams p;
  p.cart_viscous = 12.0;
  EXPECT_NEAR(aware, design_lqr(p, NominalModel(NominalKind::kExact, CartPoleParams{0.23, 0.087, 0.395, 9.81}), 0.02)
                         .spectral_radius, 1e-9);
  // Designed on the frictionless nominal model, the same LQR's linear
  // closed loop on the rig is unstable: the drag alone breaks it.
  EXPECT_GT(nominal, 1.0);
}

TEST(Lqr, EntryRejectsTheDoubleIntegratorNominalAndDescribesItsKeys) {
  const ControllerEntry entry = lqr_entry();
  EXPECT_EQ(entry.name, "lqr");
  EXPECT_EQ(test::record_keys(entry.params).keys,
            (std::vector<std::string>{"q_x", "q_x_dot", "q_theta", "q_theta_dot", "r", "x0", "theta0", "cart_viscous"}));
  const std::string prefix = "controller.lqr.";
  const ControllerContext paper{NominalModel(NominalKind::kPaper, CartPoleParams{}), 1e-3};
  EXPECT_EQ(entry.check(entry.params, paper, prefix), "");
  const ControllerContext no_cart{NominalModel(NominalKind::kDoubleIntegrator, CartPoleParams{}), 1e-3};
  const std::string message = entry.check(entry.params, no_cart, prefix);
  EXPECT_EQ(message.rfind("controller.lqr needs a nominal model with a cart", 0), 0u) << message;
  ParamSet zero_r = entry.params;
  zero_r.get<LqrParams>().r = 0.0;
  EXPECT_EQ(entry.check(zero_r, paper, prefix), "controller.lqr.r = 0 must be > 0");
  const auto controller = entry.make(entry.params, paper);
  EXPECT_EQ(controller->name(), "lqr");
  EXPECT_EQ(controller->signals()[0].name, "cost_to_go");
}

}  // namespace
}  // namespace cartpole
