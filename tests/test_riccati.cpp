// DARE solver: the scalar closed form, the double integrator against the
// continuous-time closed form as T -> 0, the residual, value iteration, and
// the error for a pair that is not stabilizable.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>


#include "cartpole/control/riccati.h"
#include "cartpole/model/eigenvalues.h"
#include "cartpole/model/linearization.h"

namespace cartpole {
namespace {

Eigen::MatrixXd scalar(double v) { return Eigen::MatrixXd::Constant(1, 1, v); }

// Scalar DARE p = q + a^2 p - a^2 b^2 p^2 / (r + b^2 p), multiplied out:
//   b^2 p^2 + (r (1 - a^2) - q b^2) p - q r = 0,
// whose positive root is p = (-c + sqrt(c^2 + 4 b^2 q r)) / (2 b^2),
// c = r (1 - a^2) - q b^2. For a = 1.2, b = 0.5, q = 2, r = 3: c = -1.82,
// p = (1.82 + sqrt(9.3124)) / 0.5 = 9.743245038502..., and
// k = a b p / (r + b^2 p) = 1.075450699791...; a - b k = 0.66227... (stable).
TEST(Riccati, ScalarCaseMatchesTheClosedFormRoot) {
  const double a = 1.2, b = 0.5, q = 2.0, r = 3.0;
  const double c = r * (1.0 - a * a) - q * b * b;
  const double p = (-c + std::sqrt(c * c + 4.0 * b * b * q * r)) / (2.0 * b * b);
  EXPECT_NEAR(p, 9.743245038502058, 1e-12);
  const DareSolution s = solve_dare(scalar(a), scalar(b), scalar(q), scalar(r));
  EXPECT_NEAR(s.P(0, 0), p, 1e-11);
  EXPECT_NEAR(s.K(0, 0), 1.0754506997919524, 1e-11);
  EXPECT_NEAR(s.spectral_radius, a - b * s.K(0, 0), 1e-12);
}

struct DoubleIntegrator {
  Eigen::MatrixXd A, B, Q, R;
};

// z = (p, v), v_dot = u, discretized by ZOH at T, with the sampled cost
// Q T, R T (the continuous integral over one period).
DoubleIntegrator double_integrator(double T, double q1, double q2, double r) {
  DoubleIntegrator d;
  d.A = Eigen::MatrixXd(2, 2);
  d.A << 1.0, T, 0.0, 1.0;
  d.B = Eigen::MatrixXd(2, 1);
  d.B << T * T / 2.0, T;
  d.Q = Eigen::MatrixXd::Zero(2, 2);
  d.Q(0, 0) = q1 * T;
  d.Q(1, 1) = q2 * T;
  d.R = scalar(r * T);
  return d;
}

TEST(Riccati, DoubleIntegratorGainApproachesTheContinuousClosedForm) {
  // Continuous: K_c = [sqrt(q1/r), sqrt(q2/r + 2 sqrt(q1/r))].
  const double q1 = 1.0, q2 = 2.0, r = 0.5;
  const double kc0 = std::sqrt(q1 / r);
  const double kc1 = std::sqrt(q2 / r + 2.0 * std::sqrt(q1 / r));
  double previous_error = 1e300;
  for (double T : {1e-1, 1e-2, 1e-3, 1e-4}) {
    const DoubleIntegrator d = double_integrator(T, q1, q2, r);
    const DareSolution s = solve_dare(d.A, d.B, d.Q, d.R);
    const double error = std::max(std::abs(s.K(0, 0) - kc0) / kc0, std::abs(s.K(0, 1) - kc1) / kc1);
    std::printf("T = %g: K = [%.6f, %.6f], K_c = [%.6f, %.6f], relative error %.2e, %d steps\n", T,
                s.K(0, 0), s.K(0, 1), kc0, kc1, error, s.iterations);
    EXPECT_LT(error, previous_error * 0.2) << "T = " << T;  // O(T): a factor ~10 per decade
    previous_error = error;
  }
  EXPECT_LT(previous_error, 1e-3);
}

TEST(Riccati, ResidualVanishesAtFiniteT) {
  const DoubleIntegrator d = double_integrator(0.1, 1.0, 2.0, 0.5);
  const DareSolution s = solve_dare(d.A, d.B, d.Q, d.R);
  EXPECT_LT(dare_residual(d.A, d.B, d.Q, d.R, s.P).cwiseAbs().maxCoeff(), 1e-13);
  EXPECT_LT((s.P - s.P.transpose()).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_GT(eigenvalues(s.P).real().minCoeff(), 0.0);
  EXPECT_LT(s.spectral_radius, 1.0);
}

TEST(Riccati, DoublingEqualsValueIteration) {
  // SDA after k steps equals 2^k value-iteration steps; both converge to P.
  Eigen::MatrixXd A(3, 3), B(3, 1);
  A << 1.1, 0.2, 0.0, 0.0, 0.9, 0.3, 0.1, 0.0, 1.05;
  B << 0.0, 0.5, 1.0;
  const Eigen::MatrixXd Q = Eigen::Vector3d(1.0, 2.0, 0.5).asDiagonal();
  const Eigen::MatrixXd R = scalar(0.7);
  Eigen::MatrixXd P = Q;
  for (int i = 0; i < 5000; ++i) P = Q + A.transpose() * P * A - A.transpose() * P * B * dare_gain(A, B, R, P);
  const DareSolution s = solve_dare(A, B, Q, R);
  EXPECT_LT((s.P - P).cwiseAbs().maxCoeff(), 1e-10 * P.norm());
}

TEST(Riccati, UncontrollableCartOfTheDoubleIntegratorNominalIsAnError) {
  // The double-integrator nominal has x_ddot = 0: the cart modes sit at
  // z = 1 and no input reaches them, so no stabilizing solution exists.
  const LinearModel c = linearize(NominalModel(NominalKind::kDoubleIntegrator, CartPoleParams{}),
                                  StateVector::Zero(), 0.0);
  const LinearModel d = discretize_zoh(c, 1e-3);
  const Eigen::MatrixXd Q = Eigen::Vector4d(10.0, 1.0, 100.0, 1.0).asDiagonal();
  EXPECT_THROW((void)solve_dare(d.A, d.B, Q, scalar(0.1)), RiccatiError);
  const Eigen::MatrixXd q_pole_only = Eigen::Vector4d(0.0, 0.0, 100.0, 1.0).asDiagonal();
  try {
    (void)solve_dare(d.A, d.B, q_pole_only, scalar(0.1));
    ADD_FAILURE() << "expected RiccatiError";
  } catch (const RiccatiError& e) {
    std::printf("%s\n", e.what());
    EXPECT_NE(std::string(e.what()).find("spectral radius"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace cartpole
