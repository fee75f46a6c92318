// Models against hand-computed values and physics invariants.
#include <cmath>
#include <utility>

#include <gtest/gtest.h>

#include "cartpole/model/exact_model.h"
#include "cartpole/model/nominal_model.h"
#include "cartpole/plant/analytic_plants.h"

namespace cartpole {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(NominalModel, PaperFAndBMatchHandComputedValuesAtUpright) {
  const NominalModel paper(NominalKind::kPaper, CartPoleParams{});
  // theta = 0: f = 0; b = 1 / (0.25 (4/3 - 0.1/1.1)) = 3.2195121951...
  EXPECT_DOUBLE_EQ(paper.f(0.0, 1.0), 0.0);
  EXPECT_NEAR(paper.b(0.0), 1.0 / (0.25 * (4.0 / 3.0 - 0.1 / 1.1)), 1e-15);
  EXPECT_NEAR(paper.b(0.0), 3.2195121951219512, 1e-12);
}

TEST(NominalModel, PaperFMatchesHandComputedValueAtGeneralState) {
  const NominalModel paper(NominalKind::kPaper, CartPoleParams{});
  // theta = 0.5, theta_dot = 2, computed by hand from eq. (32):
  const double s = std::sin(0.5), c = std::cos(0.5);
  const double den = 0.25 * (4.0 / 3.0 - 0.1 * c * c / 1.1);
  const double f = (9.81 * s - 0.1 * 0.25 * 4.0 * c * s / 1.1) / den;
  EXPECT_NEAR(paper.f(0.5, 2.0), f, 1e-13);
  // The literal number, evaluated independently with a desk calculator:
  // numerator 4.703165 - 0.038249 = 4.664916; denominator 0.25 (1.333333 - 0.070014) = 0.315830.
  EXPECT_NEAR(paper.f(0.5, 2.0), 14.770343, 1e-5);
}

TEST(NominalModel, ExactGainIsPaperGainOverTotalMass) {
  const CartPoleParams p;
  const NominalModel paper(NominalKind::kPaper, p);
  const NominalModel exact(NominalKind::kExact, p);
  for (double theta : {-1.2, -0.3, 0.0, 0.7, 1.4}) {
    EXPECT_NEAR(paper.b(theta) / exact.b(theta), 1.1, 1e-14) << theta;
    EXPECT_DOUBLE_EQ(paper.f(theta, 0.4), exact.f(theta, 0.4));
  }
  EXPECT_NEAR(paper.b(kPi / 2), 0.0, 1e-15);
}

TEST(NominalModel, TermsAreFAndBBitForBit) {
  // terms() shares sin, cos and the denominator; the controllers' commands,
  // the paper plant's RK4 stages and the lumped-Delta column must not move
  // by a bit for it.
  for (NominalKind kind : {NominalKind::kPaper, NominalKind::kExact, NominalKind::kDoubleIntegrator}) {
    const NominalModel model(kind, CartPoleParams{});
    for (double theta : {0.0, 0.3, -1.2, 1.5707963267948966, 2.9}) {
      for (double theta_dot : {0.0, -0.7, 4.0}) {
        const NominalTerms t = model.terms(theta, theta_dot);
        EXPECT_EQ(t.f, model.f(theta, theta_dot)) << theta << " " << theta_dot;
        EXPECT_EQ(t.b, model.b(theta)) << theta;
      }
    }
  }
  // At theta = 0.3, theta_dot = -0.7 by hand (paper model, m_c = 1, m_p = 0.1, half length l = 0.25):
  // f = (9.81 sin 0.3 - 0.1 0.25 0.49 cos 0.3 sin 0.3 / 1.1) / (0.25 (4/3 - 0.1 cos^2 0.3 / 1.1)).
  const double s = std::sin(0.3), c = std::cos(0.3);
  const double d = 0.25 * (4.0 / 3.0 - 0.1 * c * c / 1.1);
  const NominalTerms paper = NominalModel(NominalKind::kPaper, CartPoleParams{}).terms(0.3, -0.7);
  EXPECT_NEAR(paper.f, (9.81 * s - 0.1 * 0.25 * 0.49 * c * s / 1.1) / d, 1e-14);
  EXPECT_NEAR(paper.b, c / d, 1e-14);
}

TEST(ExactModel, ThetaAccelerationEqualsFPlusTrueGainTimesForce) {
  const CartPoleParams p;
  const ExactModel model(p);
  const NominalModel exact(NominalKind::kExact, p);
  for (double theta : {-1.0, -0.2, 0.3, 1.1}) {
    for (double force : {-7.0, 0.0, 3.5}) {
      const CartPoleState s{0.4, -1.0, theta, 0.8};
      const CartPoleDerivative d = model.derivative(s, {force, 0.0});
      EXPECT_NEAR(d.theta_ddot, exact.f(theta, 0.8) + exact.b(theta) * force, 1e-12);
      EXPECT_NEAR(model.input_gain(theta), exact.b(theta), 1e-14);
    }
  }
}

TEST(ExactModel, MassMatrixByHand) {
  const ExactModel model(CartPoleParams{});
  const Eigen::Matrix2d m = model.mass_matrix(0.6);
  EXPECT_DOUBLE_EQ(m(0, 0), 1.1);
  EXPECT_NEAR(m(0, 1), -0.1 * 0.25 * std::cos(0.6), 1e-16);
  EXPECT_NEAR(m(1, 0), m(0, 1), 0.0);
  // (4/3) m_p l^2 = m_p l^2 + m_p (2l)^2 / 12
  EXPECT_NEAR(m(1, 1), 0.1 * 0.0625 + 0.1 * 0.25 / 12.0, 1e-16);
}

TEST(ExactModel, PoleTorqueAddsExactlyTheRequestedThetaAcceleration) {
  const ExactModel model(CartPoleParams{});
  for (double theta : {-1.3, 0.0, 0.9}) {
    const CartPoleState s{0.0, 0.3, theta, -0.6};
    const double tau = model.pole_torque_for_theta_accel(theta, 0.77);
    const double base = model.derivative(s, {2.0, 0.0}).theta_ddot;
    const double disturbed = model.derivative(s, {2.0, tau}).theta_ddot;
    EXPECT_NEAR(disturbed - base, 0.77, 1e-13) << theta;
  }
}

TEST(ExactModel, PositiveForceGivesPositiveThetaAccelerationNearUpright) {
  // The sign convention: the paper's b > 0 for |theta| < pi/2, and so is the truth's.
  const ExactModel model(CartPoleParams{});
  EXPECT_GT(model.derivative({0, 0, 0, 0}, {1.0, 0.0}).theta_ddot, 0.0);
  EXPECT_LT(model.derivative({0, 0, 2.0, 0}, {1.0, 0.0}).theta_ddot -
                model.derivative({0, 0, 2.0, 0}, {0.0, 0.0}).theta_ddot,
            0.0);
}

TEST(ExactPlant, FreeSwingConservesEnergyWithRk4) {
  ExactPlant plant(CartPoleParams{}, Friction{});
  const CartPoleState start{0.0, 0.0, 0.3, 0.0};
  plant.reset(start);
  const double e0 = plant.model().energy(start);
  double worst = 0.0;
  for (int i = 0; i < 10000; ++i) {  // 10 s at dt = 1e-3
    plant.step({0.0, 0.0}, 1e-3);
    worst = std::max(worst, std::abs(plant.model().energy(plant.state()) - e0) / std::abs(e0));
  }
  std::printf("free swing 10 s: max relative energy drift %.3e\n", worst);
  EXPECT_LT(worst, 1e-8);
  // Momentum along x is conserved too: (m_c+m_p) x_dot - m_p l cos(theta) theta_dot.
  const CartPoleState s = plant.state();
  EXPECT_NEAR(1.1 * s.x_dot - 0.1 * 0.25 * std::cos(s.theta) * s.theta_dot, 0.0, 1e-12);
}

TEST(ExactPlant, ViscousFrictionDissipatesEnergy) {
  ExactPlant plant(CartPoleParams{}, Friction{0.5, 0.01});
  const CartPoleState start{0.0, 0.0, 0.3, 0.0};
  plant.reset(start);
  double previous = plant.model().energy(start);
  for (int i = 0; i < 2000; ++i) {
    plant.step({0.0, 0.0}, 1e-3);
    const double e = plant.model().energy(plant.state());
    EXPECT_LE(e, previous + 1e-12);
    previous = e;
  }
}

TEST(PaperPlant, MatchesEquation32UnderConstantInput) {
  // theta_ddot = f + b u + Delta of eq. (32), by hand for m_c = 1, m_p = 0.1,
  // l = 0.25, g = 9.81 at theta = 0.2 (cos = 0.98006658, sin = 0.19866933),
  // u = -1 N, Delta = 0.3:
  //   D = l (4/3 - m_p cos^2 / (m_c + m_p)) = 0.25 (1.33333333 - 0.08732095) = 0.31150310
  //   b = cos / D = 3.14624989
  //   theta_dot = 0:   f = g sin / D = 1.94894613 / D = 6.25658675
  //   theta_dot = 1.5: f = (1.94894613 - m_p l 2.25 cos sin / 1.1) / D
  //                      = (1.94894613 - 0.00995694) / D = 6.22462328
  // One RK4 step of 1e-6 s from rest in theta_dot gives theta_ddot to O(dt).
  for (const auto& [theta_dot, theta_ddot] : {std::pair{0.0, 6.25658675 - 3.14624989 + 0.3},
                                             std::pair{1.5, 6.22462328 - 3.14624989 + 0.3}}) {
    PaperPlant plant(CartPoleParams{});
    plant.reset({0, 0, 0.2, theta_dot});
    constexpr double kDt = 1e-6;
    plant.step({-1.0, 0.3}, kDt);
    EXPECT_NEAR((plant.state().theta_dot - theta_dot) / kDt, theta_ddot, 1e-4) << theta_dot;
    EXPECT_NEAR(plant.state().theta, 0.2 + theta_dot * kDt + 0.5 * theta_ddot * kDt * kDt, 1e-15);
    EXPECT_TRUE(std::isnan(plant.state().x));
  }
}

}  // namespace
}  // namespace cartpole
