// Dry friction in the Bullet plant (btMultiBodyJointMotor, target velocity 0,
// impulse bound friction * dt) against hand-derived rigid-body results.
//
// Sliding with the pole held: pivot_coulomb large enough that the pole stays
// locked to the cart, the cart-pole moves as one body of mass m_c + m_p, so
// Coulomb friction mu [N] decelerates it at a = mu / (m_c + m_p) until it
// stops at t* = v0 / a after d = v0^2 / (2 a). The torque needed to hold the
// hanging pole is m_p a l (< 0.1 N m here), far below the pivot bound.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include <gtest/gtest.h>

#include "cartpole/model/exact_model.h"
#include "cartpole/plant/bullet_plant.h"

namespace cartpole {
namespace {

constexpr double kPi = std::numbers::pi;
const CartPoleParams kBody{1.0, 0.1, 0.5, 9.81};
constexpr double kDt = 1e-3;

BulletPlant make(const EngineTruth& e, BulletIntegrator i = BulletIntegrator::kRk4) { return BulletPlant(kBody, Friction{}, i, e); }

TEST(TruthFriction, SlidingCartDeceleratesAtMuOverTotalMassAndStops) {
  EngineTruth e;
  e.cart_coulomb = 2.0;
  e.pivot_coulomb = 50.0;  // holds the pole
  BulletPlant plant = make(e);
  const double v0 = 1.0;
  plant.reset({0.0, v0, kPi, 0.0});
  const double a = e.cart_coulomb / kBody.total_mass();
  const double t_stop = v0 / a, d_stop = v0 * v0 / (2.0 * a);
  double worst_v = 0.0, worst_theta = 0.0;
  for (int k = 1; k <= 1000; ++k) {
    plant.step({0.0, 0.0}, kDt);
    const double t = k * kDt;
    const double v_expected = std::max(0.0, v0 - a * t);
    worst_v = std::max(worst_v, std::abs(plant.state().x_dot - v_expected));
    worst_theta = std::max(worst_theta, std::abs(plant.state().theta - kPi));
  }
  std::printf("a = %.6f m/s^2, t* = %.4f s, d* = %.6f m; measured x = %.6f m, v = %.3e m/s, "
              "worst |v - v_expected| = %.3e m/s, worst |theta - pi| = %.3e rad\n",
              a, t_stop, d_stop, plant.state().x, plant.state().x_dot, worst_v, worst_theta);
  EXPECT_LT(worst_v, 1e-9);
  EXPECT_LT(worst_theta, 1e-9);
  EXPECT_EQ(plant.state().x_dot, 0.0);
  // Positions follow the velocities with one step's lag at most.
  EXPECT_NEAR(plant.state().x, d_stop, v0 * kDt);
}

TEST(TruthFriction, StictionHoldsBelowTheStaticLimitAndReleasesAbove) {
  EngineTruth e;
  e.cart_coulomb = 1.0;
  e.cart_static = 2.0;
  e.pivot_coulomb = 50.0;
  BulletPlant plant = make(e);
  plant.reset({0.0, 0.0, kPi, 0.0});
  for (int k = 0; k < 1000; ++k) plant.step({1.9, 0.0}, kDt);
  std::printf("F = 1.9 N < 2 N for 1 s: x = %.3e m, x_dot = %.3e m/s\n", plant.state().x, plant.state().x_dot);
  EXPECT_LT(std::abs(plant.state().x), 1e-15);  // solver round-off, measured 2e-19
  EXPECT_LT(std::abs(plant.state().x_dot), 1e-15);

  // Above the limit it breaks away, then slides against cart_coulomb:
  // after the first step (net F - F_s) it accelerates at (F - mu) / (m_c + m_p).
  plant.reset({0.0, 0.0, kPi, 0.0});
  const double f = 2.1;
  for (int k = 0; k < 1000; ++k) plant.step({f, 0.0}, kDt);
  const double m = kBody.total_mass();
  const double expected = (f - e.cart_static) / m * kDt + (f - e.cart_coulomb) / m * 999 * kDt;
  std::printf("F = 2.1 N for 1 s: x_dot = %.9f m/s, expected %.9f m/s\n", plant.state().x_dot, expected);
  EXPECT_NEAR(plant.state().x_dot, expected, 1e-9);
}

TEST(TruthFriction, EnergyNeverIncreasesWithOnlyFrictionOn) {
  EngineTruth e;
  e.cart_coulomb = 0.3;
  e.pivot_coulomb = 0.01;
  BulletPlant plant = make(e);
  const ExactModel model(kBody);
  plant.reset({0.0, 0.5, 1.0, 0.0});
  double previous = model.energy(plant.state()), worst_rise = -1e300;
  const double e0 = previous;
  for (int k = 0; k < 10000; ++k) {
    plant.step({0.0, 0.0}, kDt);
    const double now = model.energy(plant.state());
    worst_rise = std::max(worst_rise, now - previous);
    previous = now;
  }
  std::printf("E0 = %.6f J, E(10 s) = %.6f J, largest one-step rise = %.3e J\n", e0, previous, worst_rise);
  EXPECT_LT(worst_rise, 1e-9 * std::abs(e0));
  EXPECT_LT(previous, e0 - 0.1);
}

TEST(TruthFriction, PivotCoulombStopsAFreeSwingInTheLinearBudget) {
  // Cart held by a large stiction bound: a pendulum with dry pivot friction
  // T loses 2 T |dtheta| per half swing; a small swing from theta0 about the
  // hanging position stops within theta0 / (2 T / (m_p g l)) half swings.
  EngineTruth e;
  e.cart_coulomb = 1000.0;
  e.pivot_coulomb = 0.005;
  BulletPlant plant = make(e);
  plant.reset({0.0, 0.0, kPi - 0.2, 0.0});
  for (int k = 0; k < 20000; ++k) plant.step({0.0, 0.0}, kDt);
  const double band = e.pivot_coulomb / (kBody.pole_mass * kBody.gravity * kBody.half_length());
  std::printf("rest at theta - pi = %.4f rad, dead band +-%.4f rad, theta_dot = %.2e rad/s\n",
              plant.state().theta - kPi, band, plant.state().theta_dot);
  EXPECT_LE(std::abs(plant.state().theta - kPi), band * 1.01);
  EXPECT_LT(std::abs(plant.state().theta_dot), 1e-8);
  EXPECT_LT(std::abs(plant.state().x), 1e-12);
}

TEST(TruthFriction, BadValuesAreRefused) {
  EngineTruth e;
  e.cart_coulomb = -1.0;
  EXPECT_THROW(make(e), std::invalid_argument);
  e.cart_coulomb = 2.0;
  e.cart_static = 1.0;
  EXPECT_THROW(make(e), std::invalid_argument);
  e.cart_static = 0.0;  // 0 = same as cart_coulomb
  EXPECT_NO_THROW(make(e));
}

}  // namespace
}  // namespace cartpole
