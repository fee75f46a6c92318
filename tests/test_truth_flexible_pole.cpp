// The flexible pole: the stiffness from the first bending frequency
// (model/flexible_pole.h) checked by hand, and the Bullet plant's segments
// against it: the clamped mode's frequency, energy, and the rigid limit.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "cartpole/model/flexible_pole.h"
#include "cartpole/plant/bullet_plant.h"
#include "cartpole/plant/truth_rules.h"

namespace cartpole {
namespace {

constexpr double kPi = std::numbers::pi;
const CartPoleParams kBody{1.0, 0.1, 0.5, 9.81};

TEST(FlexiblePole, TwoSegmentsGiveTheHingedRodByHand) {
  // One spring joint at L/2 carrying a rod of m/2, length L/2:
  // M = (m/2)(L/2)^2/3 about the joint, k = omega^2 M.
  const FlexiblePole pole = make_flexible_pole({0.1, 0.5, 0.0}, {2, 10.0, 0.05});
  const double inertia = 0.05 * 0.25 * 0.25 / 3.0;
  const double omega = 2.0 * kPi * 10.0;
  EXPECT_NEAR(pole.stiffness, omega * omega * inertia, 1e-15);
  EXPECT_NEAR(pole.damping, 2.0 * 0.05 * pole.stiffness / omega, 1e-15);
  EXPECT_NEAR(pole.omega_highest, omega, 1e-9);
}

TEST(FlexiblePole, TheMassMatrixIsTheKineticEnergyOfTheBentPole) {
  // Three segments, tip mass: q^T M q / 2 against a numerical integral of
  // the transverse speed over the pole, for q_dot = (1, -2).
  const double m = 0.1, length = 0.6, tip = 0.03;
  const Eigen::MatrixXd mm = clamped_bending_mass_matrix({m, length, tip}, 3);
  ASSERT_EQ(mm.rows(), 2);
  const double r2 = 0.2, r3 = 0.4, q2 = 1.0, q3 = -2.0;
  const auto speed = [&](double s) { return q2 * std::max(0.0, s - r2) + q3 * std::max(0.0, s - r3); };
  double kinetic = 0.0;
  const int n = 600000;
  for (int i = 0; i < n; ++i) {
    const double s = (i + 0.5) * length / n;
    kinetic += 0.5 * (m / length) * speed(s) * speed(s) * (length / n);
  }
  kinetic += 0.5 * tip * speed(length) * speed(length);
  const Eigen::Vector2d q(q2, q3);
  EXPECT_NEAR(0.5 * q.dot(mm * q), kinetic, 1e-9);
}

TEST(FlexiblePole, TheResolvableFrequencyFallsWithTheStepAndTheSegments) {
  EXPECT_TRUE(std::isinf(max_bending_hz({0.1, 0.5, 0.0}, 1, 0.02, 1e-3)));
  const double two = max_bending_hz({0.1, 0.5, 0.0}, 2, 0.02, 1e-3);
  EXPECT_NEAR(two, 1.0 / (2.0 * kPi * 1e-3), 1e-9);  // one mode: omega dt <= 1
  EXPECT_LT(max_bending_hz({0.1, 0.5, 0.0}, 4, 0.02, 1e-3), max_bending_hz({0.1, 0.5, 0.0}, 3, 0.02, 1e-3));
  EXPECT_NEAR(max_bending_hz({0.1, 0.5, 0.0}, 3, 0.02, 1e-4), 10.0 * max_bending_hz({0.1, 0.5, 0.0}, 3, 0.02, 1e-3),
              1e-6);
}

TEST(FlexiblePole, ThePlantRefusesASpecTheTruthRulesRefuse) {
  // The rules are checked once (plant/truth_rules.h); the plant throws
  // their message.
  EngineTruth no_bending;
  no_bending.pole_segments = 2;
  EngineTruth no_segments;
  no_segments.pole_segments = 0;
  no_segments.pole_bending_hz = 5.0;
  for (const auto& [engine, message] :
       {std::pair{no_bending, "truth.pole_bending_hz = 0.0 must be > 0 when truth.pole_segments = 2 > 1"},
        std::pair{no_segments, "truth.pole_segments = 0 must be at least 1 (1 = a rigid pole)"}}) {
    EXPECT_EQ(broken_truth_rule(kBody, engine), message);
    try {
      (void)BulletPlant(kBody, Friction{}, BulletIntegrator::kRk4, engine);
      ADD_FAILURE() << message;
    } catch (const std::invalid_argument& e) {
      EXPECT_STREQ(e.what(), message);
    }
  }
}

// Clamped (stiction on both joints), no gravity, every joint bent by 0.01
// rad, the faster modes left to decay for a second, then counted.
double clamped_first_mode_hz(int segments, double hz, double dt) {
  CartPoleParams weightless = kBody;
  weightless.gravity = 0.0;
  EngineTruth e;
  e.pole_segments = static_cast<std::uint64_t>(segments);
  e.pole_bending_hz = hz;
  e.pole_damping_ratio = 0.02;
  e.cart_coulomb = e.cart_static = e.pivot_coulomb = 1e9;
  BulletPlant plant(weightless, Friction{}, BulletIntegrator::kRk4, e);
  plant.reset({});
  for (int joint = 0; joint + 1 < segments; ++joint) plant.set_bending_angle(joint, 0.01);
  for (int k = 0; k < static_cast<int>(1.0 / dt); ++k) plant.step({0.0, 0.0}, dt);
  const int last = segments - 2;
  double previous = plant.bending_angle(last), first = -1.0, final = 0.0;
  int crossings = 0;
  for (int k = 0; k < static_cast<int>(3.0 / dt); ++k) {
    plant.step({0.0, 0.0}, dt);
    const double q = plant.bending_angle(last);
    if (previous < 0.0 && q >= 0.0) {
      const double t = (k + previous / (previous - q)) * dt;
      if (first < 0.0) first = t;
      final = t;
      ++crossings;
    }
    previous = q;
  }
  EXPECT_NEAR(plant.state().theta, 0.0, 1e-8);  // the pivot stayed clamped
  EXPECT_GT(crossings, 10);
  return (crossings - 1) / (final - first);
}

TEST(FlexiblePole, TheClampedFirstModeHasTheAskedFrequency) {
  EXPECT_NEAR(clamped_first_mode_hz(2, 12.0, 1e-3), 12.0, 0.03 * 12.0);
  EXPECT_NEAR(clamped_first_mode_hz(3, 8.0, 1e-3), 8.0, 0.03 * 8.0);
  EXPECT_NEAR(clamped_first_mode_hz(5, 4.0, 2e-4), 4.0, 0.03 * 4.0);
}

TEST(FlexiblePole, BulletsKineticEnergyIsTheRigidPolesForOneSegment) {
  BulletPlant plant(kBody, Friction{}, BulletIntegrator::kRk4);
  const CartPoleState s{0.1, 0.7, 0.4, -1.3};
  plant.reset(s);
  const double potential = plant.model().energy({s.x, 0.0, s.theta, 0.0});
  EXPECT_NEAR(plant.kinetic_energy(), plant.model().energy(s) - potential, 1e-12);
}

// Kinetic plus spring energy of a free, undamped, weightless 3-segment pole
// bent and let go, relative to its start: the range over each 4 s window.
struct EnergyWindow {
  double low = 1e300;
  double high = 0.0;
};

std::vector<EnergyWindow> free_pole_energy(double dt) {
  CartPoleParams weightless = kBody;
  weightless.gravity = 0.0;
  EngineTruth e;
  e.pole_segments = 3;
  e.pole_bending_hz = 15.0;
  e.pole_damping_ratio = 0.0;
  BulletPlant plant(weightless, Friction{}, BulletIntegrator::kRk4, e);
  plant.reset({});
  plant.set_bending_angle(0, 0.02);
  plant.set_bending_angle(1, -0.01);
  const double e0 = plant.kinetic_energy() + plant.spring_energy();
  std::vector<EnergyWindow> windows(5);
  const long per_window = std::lround(4.0 / dt);
  for (long k = 0; k < 5 * per_window; ++k) {
    plant.step({0.0, 0.0}, dt);
    const double ratio = (plant.kinetic_energy() + plant.spring_energy()) / e0;
    EnergyWindow& w = windows[static_cast<std::size_t>(k / per_window)];
    w.low = std::min(w.low, ratio);
    w.high = std::max(w.high, ratio);
  }
  return windows;
}

TEST(FlexiblePole, AnUndampedFreePoleNeitherPumpsNorLosesItsEnergy) {
  // The mid-step spring gives a map of determinant 1: the energy oscillates
  // within the step's O(omega dt) band (the highest mode here has omega dt
  // = 0.63 at 1 ms) and does not grow, where a spring held at the step's
  // start would pump each mode by about (omega dt)^2 / 4 per step. Measured
  // at 1 ms: [0.99, 1.16] in the first 4 s, [0.95, 1.11] in the last; at
  // 0.25 ms within 1%.
  const std::vector<EnergyWindow> coarse = free_pole_energy(1e-3);
  EXPECT_LE(coarse.back().high, coarse.front().high);
  EXPECT_GT(coarse.back().low, 0.9);
  EXPECT_LT(coarse.front().high, 1.25);
  for (const EnergyWindow& w : free_pole_energy(2.5e-4)) {
    EXPECT_GT(w.low, 0.99);
    EXPECT_LT(w.high, 1.01);
  }
}

TEST(FlexiblePole, AStifferPoleSwingsCloserToTheRigidOne) {
  BulletPlant rigid(kBody, Friction{}, BulletIntegrator::kRk4);
  double previous = 1e9;
  for (double hz : {4.0, 8.0, 16.0, 32.0}) {
    EngineTruth e;
    e.pole_segments = 2;
    e.pole_bending_hz = hz;
    BulletPlant flexible(kBody, Friction{}, BulletIntegrator::kRk4, e);
    rigid.reset({0.0, 0.0, 0.3, 0.0});
    flexible.reset({0.0, 0.0, 0.3, 0.0});
    double gap = 0.0;
    for (int k = 0; k < 3000; ++k) {
      rigid.step({0.0, 0.0}, 1e-3);
      flexible.step({0.0, 0.0}, 1e-3);
      gap = std::max(gap, std::abs(rigid.state().theta - flexible.state().theta));
    }
    EXPECT_LT(gap, 0.5 * previous) << hz << " Hz";
    previous = gap;
  }
  EXPECT_LT(previous, 0.01);
}

TEST(FlexiblePole, BendingJointsOutsideThePoleAreRefused) {
  EngineTruth e;
  e.pole_segments = 3;
  e.pole_bending_hz = 5.0;
  BulletPlant plant(kBody, Friction{}, BulletIntegrator::kRk4, e);
  EXPECT_NO_THROW(plant.set_bending_angle(1, 0.1));
  EXPECT_EQ(plant.bending_angle(1), 0.1);
  EXPECT_THROW(plant.set_bending_angle(2, 0.1), std::invalid_argument);
  EXPECT_THROW((void)BulletPlant(kBody, Friction{}, BulletIntegrator::kRk4).bending_angle(0), std::invalid_argument);
}

TEST(FlexiblePole, OneSegmentIsTheRigidPoleBitForBit) {
  EngineTruth one;
  one.pole_segments = 1;
  one.pole_bending_hz = 7.0;  // ignored
  BulletPlant a(kBody, Friction{}, BulletIntegrator::kRk4);
  BulletPlant b(kBody, Friction{}, BulletIntegrator::kRk4, one);
  a.reset({0.1, 0.2, 0.4, -0.3});
  b.reset({0.1, 0.2, 0.4, -0.3});
  for (int k = 0; k < 2000; ++k) {
    a.step({1.0, 0.5}, 1e-3);
    b.step({1.0, 0.5}, 1e-3);
  }
  EXPECT_EQ(a.state().theta, b.state().theta);
  EXPECT_EQ(a.state().x, b.state().x);
  EXPECT_EQ((a.pole_tip_position() - b.pole_tip_position()).norm(), 0.0);
}

}  // namespace
}  // namespace cartpole
