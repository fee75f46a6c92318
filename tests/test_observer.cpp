// The derivative-free observer equals the low-pass filter of eq. (16).
#include <cmath>

#include <gtest/gtest.h>

#include "cartpole/control/disturbance_observer.h"

namespace cartpole {
namespace {

// Sampled with period T, the observer sees x2(t) = sin t with a zero model
// (f + b u = 0), so (16) says Delta_hat = 1/(tau p + 1) cos t, whose
// zero-state response is (cos t + tau sin t - e^{-t/tau}) / (1 + tau^2).
TEST(DisturbanceObserver, EqualsFirstOrderLowPassOfEq16OnAKnownSignal) {
  const double tau = 0.05;
  const double period = 1e-4;
  DisturbanceObserver observer(tau);
  observer.reset(std::sin(0.0));
  double worst = 0.0;
  for (int k = 0; k <= 50000; ++k) {
    const double t = k * period;
    const double estimate = observer.estimate(std::sin(t));
    const double exact = (std::cos(t) + tau * std::sin(t) - std::exp(-t / tau)) / (1.0 + tau * tau);
    worst = std::max(worst, std::abs(estimate - exact));
    observer.advance(0.0, estimate, period);
  }
  std::printf("max |Delta_hat - LPF(cos t)| over 5 s = %.3e\n", worst);
  EXPECT_LT(worst, 2e-3);  // first-order in T: T / tau = 2e-3
}

TEST(DisturbanceObserver, ErrorShrinksLinearlyWithThePeriod) {
  const auto worst_error = [](double period) {
    const double tau = 0.05;
    DisturbanceObserver observer(tau);
    observer.reset(0.0);
    double worst = 0.0;
    for (int k = 0; k * period <= 2.0; ++k) {
      const double t = k * period;
      const double estimate = observer.estimate(std::sin(t));
      const double exact = (std::cos(t) + tau * std::sin(t) - std::exp(-t / tau)) / (1.0 + tau * tau);
      worst = std::max(worst, std::abs(estimate - exact));
      observer.advance(0.0, estimate, period);
    }
    return worst;
  };
  const double coarse = worst_error(4e-4);
  const double fine = worst_error(2e-4);
  std::printf("error at T = 4e-4: %.3e, at 2e-4: %.3e\n", coarse, fine);
  EXPECT_NEAR(coarse / fine, 2.0, 0.2);
}

TEST(DisturbanceObserver, RecoversAConstantDisturbanceBehindAKnownModel) {
  // x2_dot = g(t) + d with g known to the observer: Delta_hat -> d.
  const double d = 0.7, tau = 0.02, period = 1e-3;
  DisturbanceObserver observer(tau);
  double x2 = 0.0;
  observer.reset(x2);
  double estimate = 0.0;
  for (int k = 0; k < 1000; ++k) {
    const double t = k * period;
    const double g = std::cos(3.0 * t);
    estimate = observer.estimate(x2);
    observer.advance(g, estimate, period);
    x2 += period * (g + d);  // the same Euler rule: the estimate is exact in the limit
  }
  EXPECT_NEAR(estimate, d, 1e-9);
}

}  // namespace
}  // namespace cartpole
