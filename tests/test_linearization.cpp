// Linearization of the 4-state nominal model: the upright Jacobian against
// the hand-derived one, the analytic form against central differences, the
// nominal cart equation against the rigid-body model, and the ZOH.
#include <cmath>

#include <gtest/gtest.h>

#include "cartpole/model/exact_model.h"
#include "cartpole/model/eigenvalues.h"
#include "cartpole/model/linearization.h"
#include "cartpole/model/nominal_model.h"

namespace cartpole {
namespace {

// Upright, nominal parameters m_c = 1, m_p = 0.1, l = 0.25, g = 9.81:
//   M = m_c + m_p = 1.1, D0 = l (4/3 - m_p/M) = 0.25 (4/3 - 1/11) = 41/132
//   A[3][2] = g / D0                 = 9.81 * 132/41        = 31.583414...
//   A[1][2] = m_p l g / (M D0)       = 0.025 * 9.81 * 120/41 = 0.717805...
//   paper: B[3] = 1 / D0 = 132/41 = 3.219512..., B[1] = (1 + m_p l B[3]) / M = 0.982262...
//   exact: B[3] = 1 / (M D0) = 120/41 = 2.926829..., B[1] = (4/3) / ((4/3) M - m_p) = 40/41
TEST(Linearization, UprightMatchesTheHandDerivedJacobian) {
  const CartPoleParams p;
  const double m = p.total_mass();
  const double d0 = p.half_length() * (4.0 / 3.0 - p.pole_mass / m);
  ASSERT_NEAR(d0, 41.0 / 132.0, 1e-15);
  const double a32 = p.gravity / d0;
  const double a12 = p.pole_mass * p.half_length() * p.gravity / (m * d0);
  EXPECT_NEAR(a32, 31.58341463414634, 1e-12);
  EXPECT_NEAR(a12, 0.7178048780487805, 1e-12);

  for (NominalKind kind : {NominalKind::kPaper, NominalKind::kExact}) {
    const NominalModel model(kind, p);
    const LinearModel lin = linearize(model, StateVector::Zero(), 0.0);
    const double b3 = kind == NominalKind::kPaper ? 132.0 / 41.0 : 120.0 / 41.0;
    const double b1 = (1.0 + p.pole_mass * p.half_length() * b3) / m;
    Eigen::Matrix4d expected_a;
    expected_a << 0, 1, 0, 0,
                  0, 0, a12, 0,
                  0, 0, 0, 1,
                  0, 0, a32, 0;
    EXPECT_LT((lin.A - expected_a).cwiseAbs().maxCoeff(), 1e-12) << to_string(kind) << "\n" << lin.A;
    EXPECT_NEAR(lin.B(3), b3, 1e-12) << to_string(kind);
    EXPECT_NEAR(lin.B(1), b1, 1e-12) << to_string(kind);
    EXPECT_EQ(lin.B(0), 0.0);
    EXPECT_EQ(lin.B(2), 0.0);
  }
  const LinearModel exact = linearize(NominalModel(NominalKind::kExact, p), StateVector::Zero(), 0.0);
  EXPECT_NEAR(exact.B(1), 40.0 / 41.0, 1e-12);
}

TEST(Linearization, ExactNominalDerivativeEqualsTheRigidBodyModel) {
  const CartPoleParams p;
  const NominalModel nominal(NominalKind::kExact, p);
  const ExactModel exact(p);
  for (double theta : {-1.3, -0.4, 0.0, 0.7, 2.5}) {
    for (double theta_dot : {-2.0, 0.0, 1.5}) {
      const StateVector z(0.3, -0.7, theta, theta_dot);
      const double u = 4.0 * theta - 1.0;
      const StateVector zd = nominal_derivative(nominal, z, u);
      const CartPoleDerivative ed = exact.derivative({z(0), z(1), z(2), z(3)}, {u, 0.0});
      EXPECT_NEAR(zd(0), ed.x_dot, 1e-12);
      EXPECT_NEAR(zd(1), ed.x_ddot, 1e-12) << theta << " " << theta_dot;
      EXPECT_NEAR(zd(2), ed.theta_dot, 1e-12);
      EXPECT_NEAR(zd(3), ed.theta_ddot, 1e-12) << theta << " " << theta_dot;
    }
  }
}

TEST(Linearization, AnalyticJacobianMatchesCentralDifferences) {
  const CartPoleParams p;
  for (NominalKind kind : {NominalKind::kPaper, NominalKind::kExact, NominalKind::kDoubleIntegrator}) {
    const NominalModel model(kind, p);
    const Dynamics dynamics = [&model](const StateVector& z, double u) {
      return nominal_derivative(model, z, u);
    };
    for (double theta : {-1.2, -0.3, 0.0, 0.5, 1.4, 2.8}) {
      for (double theta_dot : {-3.0, 0.0, 2.0}) {
        const StateVector z(0.2, 0.4, theta, theta_dot);
        const double u = -3.0 + 2.0 * theta;
        const LinearModel analytic = linearize(model, z, u);
        const LinearModel numeric = linearize_numerically(dynamics, z, u, 1e-5);
        EXPECT_LT((analytic.A - numeric.A).cwiseAbs().maxCoeff(), 1e-7)
            << to_string(kind) << " theta " << theta << " theta_dot " << theta_dot << "\n"
            << analytic.A << "\n\n" << numeric.A;
        EXPECT_LT((analytic.B - numeric.B).cwiseAbs().maxCoeff(), 1e-7) << to_string(kind);
      }
    }
  }
}

TEST(Linearization, DoubleIntegratorNominalHasNoCart) {
  const NominalModel model(NominalKind::kDoubleIntegrator, CartPoleParams{});
  const StateVector z(1.0, 2.0, 0.3, -0.5);
  const StateVector zd = nominal_derivative(model, z, 7.0);
  EXPECT_EQ(zd(0), 2.0);
  EXPECT_EQ(zd(1), 0.0);
  EXPECT_EQ(zd(2), -0.5);
  EXPECT_EQ(zd(3), 7.0);
}

TEST(Linearization, UprightEigenvaluesAreTheFallingPoleAndTheFreeCart) {
  // A at upright: two zero eigenvalues (free cart) and +-sqrt(A[3][2]).
  const LinearModel lin =
      linearize(NominalModel(NominalKind::kExact, CartPoleParams{}), StateVector::Zero(), 0.0);
  const Eigen::Vector4cd ev = eigenvalues(lin.A);
  const double root = std::sqrt(lin.A(3, 2));
  int zeros = 0, plus = 0, minus = 0;
  for (const auto& e : ev) {
    EXPECT_NEAR(e.imag(), 0.0, 1e-9);
    zeros += std::abs(e.real()) < 1e-9;
    plus += std::abs(e.real() - root) < 1e-9;
    minus += std::abs(e.real() + root) < 1e-9;
  }
  EXPECT_EQ(zeros, 2);
  EXPECT_EQ(plus, 1);
  EXPECT_EQ(minus, 1);
}

TEST(Linearization, ZeroOrderHoldOfADoubleIntegratorIsClosedForm) {
  // z = (p, v), v_dot = u: A_d = [[1, T], [0, 1]], B_d = (T^2/2, T).
  LinearModel c{Eigen::Matrix4d::Zero(), Eigen::Vector4d::Zero()};
  c.A(0, 1) = 1.0;
  c.B(1) = 1.0;
  const double T = 0.05;
  const LinearModel d = discretize_zoh(c, T);
  Eigen::Matrix4d expected = Eigen::Matrix4d::Identity();
  expected(0, 1) = T;
  EXPECT_LT((d.A - expected).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_NEAR(d.B(0), T * T / 2.0, 1e-15);
  EXPECT_NEAR(d.B(1), T, 1e-15);
}

TEST(Linearization, ZeroOrderHoldOfTheUprightPoleMatchesTheScalarExponential) {
  // The (theta, theta_dot) block at upright is [[0, 1], [a, 0]]: its
  // exponential is [[cosh wT, sinh(wT)/w], [w sinh wT, cosh wT]], w = sqrt(a),
  // and the input column is b times the integral of its second column over
  // [0, T]: B_d = b ((cosh wT - 1)/a, sinh(wT)/w).
  const LinearModel c =
      linearize(NominalModel(NominalKind::kPaper, CartPoleParams{}), StateVector::Zero(), 0.0);
  const double T = 0.01;
  const LinearModel d = discretize_zoh(c, T);
  const double a = c.A(3, 2);
  const double w = std::sqrt(a);
  EXPECT_NEAR(d.A(2, 2), std::cosh(w * T), 1e-13);
  EXPECT_NEAR(d.A(2, 3), std::sinh(w * T) / w, 1e-13);
  EXPECT_NEAR(d.A(3, 2), w * std::sinh(w * T), 1e-13);
  EXPECT_NEAR(d.B(2), c.B(3) * (std::cosh(w * T) - 1.0) / a, 1e-13);
  EXPECT_NEAR(d.B(3), c.B(3) * std::sinh(w * T) / w, 1e-13);
}

}  // namespace
}  // namespace cartpole
