// AFTSMC-DO: the corrected law's closed loop, the printed law's, sigma and (25).
#include <array>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "cartpole/control/aftsmc_do.h"
#include "cartpole/control/sliding_math.h"
#include "cartpole/model/nominal_model.h"

namespace cartpole {
namespace {

struct RandomCase {
  double theta, theta_dot, sigma, rho_hat, delta_hat, delta;
  ReferenceSample ref;
};

RandomCase draw(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);  // test inputs only
  return {1.2 * u(rng),       2.0 * u(rng),       0.3 * u(rng),
          2.0 + 2.0 * u(rng), 0.8 * u(rng),       0.5 + 0.8 * u(rng),
          {1.0 + 0.5 * u(rng), 0.5 * u(rng), 3.0 * u(rng)}};
}

// s(h) of (17) along the nominal plant x2_dot = f + b u + Delta driven by u
// held from the case's state at t = 0, the reference moving with its rate and
// acceleration: one RK4 step of (x1, x2) over h (h < 0 steps back).
double surface_after(const AftsmcDoParams& p, const NominalModel& m, const RandomCase& c, double u, double h) {
  const auto accel = [&](double x1, double x2) { return m.f(x1, x2) + m.b(x1) * u + c.delta; };
  const double x1 = c.theta, x2 = c.theta_dot;
  const double k1x = x2, k1v = accel(x1, x2);
  const double k2x = x2 + 0.5 * h * k1v, k2v = accel(x1 + 0.5 * h * k1x, x2 + 0.5 * h * k1v);
  const double k3x = x2 + 0.5 * h * k2v, k3v = accel(x1 + 0.5 * h * k2x, x2 + 0.5 * h * k2v);
  const double k4x = x2 + h * k3v, k4v = accel(x1 + h * k3x, x2 + h * k3v);
  const double x1_h = x1 + h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
  const double x2_h = x2 + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
  const double xd = c.ref.value + c.ref.rate * h + 0.5 * c.ref.accel * h * h;
  const double xd_dot = c.ref.rate + c.ref.accel * h;
  return aftsmc_surface(p, {x1_h - xd, x2_h - xd_dot});
}

// s_dot at t = 0 when the plant is driven by u: the central difference of
// s(t) along the trajectory, independent of (18).
double s_dot_under(const AftsmcDoParams& p, const NominalModel& m, const RandomCase& c, double u) {
  constexpr double kH = 1e-6;  // [s]
  return (surface_after(p, m, c, u, kH) - surface_after(p, m, c, u, -kH)) / (2.0 * kH);
}

// The tolerance of a central difference of s over +-1e-6 s (rounding of s
// over 2e-6 s dominates).
double fd_tolerance(double s_dot) { return 1e-6 * (1.0 + std::abs(s_dot)); }

double expected_s_dot(const AftsmcDoParams& p, const RandomCase& c) {
  const double s = aftsmc_surface(p, {c.theta - c.ref.value, c.theta_dot - c.ref.rate});
  return -p.k1 * sig_pow(s, p.gamma1) - p.k2 * sig_pow(s, p.gamma2) -
         c.rho_hat * sat(c.sigma / p.delta) + (c.delta - c.delta_hat);
}

TEST(AftsmcDo, CorrectedLawGivesTheClosedLoopOfTheProof) {
  AftsmcDoParams p;
  const NominalModel model(NominalKind::kPaper, CartPoleParams{});
  std::mt19937_64 rng(7);
  for (int i = 0; i < 1000; ++i) {
    const RandomCase c = draw(rng);
    const TrackingError e{c.theta - c.ref.value, c.theta_dot - c.ref.rate};
    const double u = aftsmc_command(p, model.f(c.theta, c.theta_dot), model.b(c.theta), e, c.ref,
                                    c.sigma, c.rho_hat, c.delta_hat);
    const double expected = expected_s_dot(p, c);
    ASSERT_NEAR(s_dot_under(p, model, c, u), expected, fd_tolerance(expected)) << "case " << i;
  }
}

TEST(AftsmcDo, PrintedLawDoesNotGiveTheClosedLoopOfTheProof) {
  AftsmcDoParams p;
  p.law = AftsmcLaw::kPrinted;
  const NominalModel model(NominalKind::kPaper, CartPoleParams{});
  std::mt19937_64 rng(7);
  int off = 0;
  double smallest = 1e300;
  for (int i = 0; i < 1000; ++i) {
    const RandomCase c = draw(rng);
    const TrackingError e{c.theta - c.ref.value, c.theta_dot - c.ref.rate};
    const double u = aftsmc_command(p, model.f(c.theta, c.theta_dot), model.b(c.theta), e, c.ref,
                                    c.sigma, c.rho_hat, c.delta_hat);
    const double gap = std::abs(s_dot_under(p, model, c, u) - expected_s_dot(p, c));
    smallest = std::min(smallest, gap);
    off += gap > 1e-3;
  }
  std::printf("printed law: %d of 1000 random states off the proof's closed loop, smallest gap %.3g\n",
              off, smallest);
  EXPECT_GE(off, 990);
}

TEST(AftsmcDo, PrintedLawDoublesTheFeedForwardInsteadOfCancellingIt) {
  // Hand check at one state: with u printed, x2_dot = -u_s - rho sat + Delta_tilde,
  // so s_dot = -2 x_d_ddot + 2(alpha terms) - k terms - rho sat + Delta_tilde.
  AftsmcDoParams p;
  p.law = AftsmcLaw::kPrinted;
  const NominalModel model(NominalKind::kPaper, CartPoleParams{});
  const RandomCase c{0.4, 0.3, 0.0, 1.0, 0.2, 0.2, {1.0, 0.1, 0.5}};
  const TrackingError e{c.theta - c.ref.value, c.theta_dot - c.ref.rate};
  const double u = aftsmc_command(p, model.f(c.theta, c.theta_dot), model.b(c.theta), e, c.ref,
                                  c.sigma, c.rho_hat, c.delta_hat);
  const double s = aftsmc_surface(p, e);
  const double expected = -2.0 * c.ref.accel + 2.0 * aftsmc_surface_rate_terms(p, e) -
                          aftsmc_reaching_terms(p, s);
  EXPECT_NEAR(s_dot_under(p, model, c, u), expected, fd_tolerance(expected));
}

TEST(AftsmcDo, SurfaceUsesTheOddPowerOfE1) {
  const AftsmcDoParams p;
  // s = e2 + 3 e1 + 2 |e1|^1.5 sign(e1): at e1 = -0.25, e2 = 0.1:
  // 0.1 - 0.75 - 2 * 0.125 = -0.9
  EXPECT_NEAR(aftsmc_surface(p, {-0.25, 0.1}), -0.9, 1e-15);
  EXPECT_NEAR(aftsmc_surface(p, {0.25, 0.1}), 0.1 + 0.75 + 0.25, 1e-15);
}

TEST(AftsmcDo, SolveSigmaByHandAndConsistent) {
  // Boundary layer: sigma = a delta / (delta + rho).
  EXPECT_NEAR(solve_sigma(0.3, 1.0, 0.1), 0.3 * 0.1 / 1.1, 1e-15);
  // Outside: sigma = a - rho sign(a).
  EXPECT_NEAR(solve_sigma(3.0, 1.0, 0.1), 2.0, 1e-15);
  EXPECT_NEAR(solve_sigma(-3.0, 1.0, 0.1), -2.0, 1e-15);
  // The solution satisfies sigma = a - rho sat(sigma / delta) everywhere.
  for (double a = -5.0; a <= 5.0; a += 0.01) {
    const double s = solve_sigma(a, 1.3, 0.05);
    ASSERT_NEAR(s, a - 1.3 * sat(s / 0.05), 1e-12) << a;
  }
}

TEST(AftsmcDo, AdaptationStaysBelowRhoMaxAndMatchesTheExactSolution) {
  AftsmcDoParams p;
  p.rho_max = 5.0;
  p.chi = 5.0;
  // Exact solution of (25) for constant |sigma| = 2 over 1 s.
  double rho = 0.1;
  for (int k = 0; k < 1000; ++k) rho = adapt_rho_hat(p, rho, 2.0, 1e-3);
  EXPECT_NEAR(rho, 5.0 - 4.9 * std::exp(-2.0 * 1.0 / 5.0), 1e-12);
  // Huge sigma and long periods: still strictly below rho_max, never decreasing.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> big(-1e8, 1e8);
  double previous = 0.1;
  rho = 0.1;
  for (int k = 0; k < 100000; ++k) {
    rho = adapt_rho_hat(p, rho, big(rng), 0.01);
    ASSERT_LT(rho, p.rho_max);
    ASSERT_GE(rho, previous);
    previous = rho;
  }
}

TEST(AftsmcDo, ControllerTelemetrySolvesTheSigmaRelation) {
  // At the first sample Delta_tilde = 0, so (19) evaluated under the selected
  // command gives a = s_dot + k terms with x2_dot = f + b u0 + Delta_hat.
  AftsmcDoParams p;
  const NominalModel model(NominalKind::kPaper, CartPoleParams{});
  AftsmcDoController controller(p, model);
  const Observation obs{0.0, 0.0, 0.0, 0.3, -0.2};
  const ReferenceSample ref{1.75, 0.0, -3.0};
  controller.reset(obs, ref);
  const double u = controller.update(obs, ref, 1e-3);
  // Telemetry in the declared order: s, sigma, rho_hat, delta_hat.
  ASSERT_EQ(controller.signals().size(), 4u);
  EXPECT_EQ(controller.signals()[0].name, "s");
  EXPECT_EQ(controller.signals()[3].name, "delta_hat");
  std::array<double, 4> tel{};
  controller.telemetry(tel);
  EXPECT_EQ(tel[3], 0.0);
  EXPECT_EQ(tel[2], p.rho_hat0);
  const TrackingError e{0.3 - 1.75, -0.2};
  EXPECT_NEAR(tel[0], aftsmc_surface(p, e), 1e-15);
  // Under the corrected law with Delta_tilde = 0, sigma = -rho sat(sigma/delta) => 0.
  EXPECT_NEAR(tel[1], 0.0, 1e-12);
  EXPECT_NEAR(u, aftsmc_command(p, model.f(0.3, -0.2), model.b(0.3), e, ref, 0.0, p.rho_hat0, 0.0),
              1e-12);
}

TEST(AftsmcDo, TheLowPassSigmaEstimatorFiltersTheMeasuredSurfaceRate) {
  // sigma_estimator = lowpass: sigma = s_dot_hat + k1 sig^g1(s) + k2 sig^g2(s)
  // with s_dot_hat = 0 at the first sample, then
  // s_dot_hat += T/(sigma_tau + T) ((s_k - s_{k-1})/T - s_dot_hat).
  AftsmcDoParams p;
  p.sigma_estimator = SigmaEstimator::kLowPass;
  p.sigma_tau = 0.004;
  const NominalModel model(NominalKind::kPaper, CartPoleParams{});
  AftsmcDoController controller(p, model);
  const double period = 1e-3;
  const ReferenceSample ref{0.0, 0.0, 0.0};
  const Observation first{0.0, 0.0, 0.0, 0.3, -0.2};
  const Observation second{period, 0.0, 0.0, 0.29, -0.25};
  controller.reset(first, ref);
  std::array<double, 4> tel{};
  (void)controller.update(first, ref, period);
  controller.telemetry(tel);
  const double s1 = aftsmc_surface(p, {0.3, -0.2});
  EXPECT_NEAR(tel[1], aftsmc_reaching_terms(p, s1), 1e-12);
  (void)controller.update(second, ref, period);
  controller.telemetry(tel);
  const double s2 = aftsmc_surface(p, {0.29, -0.25});
  const double s_dot_hat = period / (p.sigma_tau + period) * ((s2 - s1) / period);
  EXPECT_NEAR(tel[1], s_dot_hat + aftsmc_reaching_terms(p, s2), 1e-9);
  controller.reset(first, ref);  // forgets the filter
  (void)controller.update(first, ref, period);
  controller.telemetry(tel);
  EXPECT_NEAR(tel[1], aftsmc_reaching_terms(p, s1), 1e-12);
}

}  // namespace
}  // namespace cartpole
