// Bumpers at the ends of the rail (EndStopConstraint in the Bullet plant)
// against Newton's impact law, and how the loop treats them.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "cartpole/plant/bullet_plant.h"

namespace cartpole {
namespace {

constexpr double kPi = std::numbers::pi;
const CartPoleParams kBody{1.0, 0.1, 0.5, 9.81};
constexpr double kDt = 1e-3;

EngineTruth stops(double half_length, double restitution) {
  EngineTruth e;
  e.end_stop_half_length = half_length;
  e.restitution = restitution;
  return e;
}

// Coasts the cart into the stop and returns the x_dot of the step after the
// first impact.
double rebound_after_first_impact(BulletPlant& plant, int max_steps) {
  for (int k = 0; k < max_steps && plant.impacts().count == 0; ++k) plant.step({0.0, 0.0}, kDt);
  return plant.state().x_dot;
}

TEST(TruthEndStops, TheReboundSpeedIsTheRestitutionTimesTheImpactSpeedAtBothEnds) {
  for (double e : {0.0, 0.3, 0.8, 1.0}) {
    for (double v0 : {0.7, -0.7}) {
      BulletPlant plant(kBody, Friction{}, BulletIntegrator::kRk4, stops(0.3, e));
      plant.reset({0.0, v0, kPi, 0.0});  // hanging pole at rest: nothing else pushes the cart
      const double after = rebound_after_first_impact(plant, 1000);
      ASSERT_EQ(plant.impacts().count, 1u) << "e = " << e << ", v0 = " << v0;
      EXPECT_NEAR(after, -e * v0, 1e-12) << "e = " << e << ", v0 = " << v0;
      EXPECT_NEAR(plant.impacts().max_speed, std::abs(v0), 1e-12);
      EXPECT_LE(std::abs(plant.state().x), 0.3);
    }
  }
}

TEST(TruthEndStops, AnImpactKicksTheUprightPoleThroughTheMultibody) {
  // The stop acts on the cart's joint; the pole, free on its pivot, gets
  // the impulse through the articulated body: it starts to swing.
  BulletPlant plant(kBody, Friction{}, BulletIntegrator::kRk4, stops(0.3, 0.5));
  plant.reset({0.0, 1.0, 0.0, 0.0});
  rebound_after_first_impact(plant, 1000);
  ASSERT_EQ(plant.impacts().count, 1u);
  // The cart is thrown back (Delta v = -1.5 m/s) while the pole's tip
  // carries on towards +x: the pole leans to +x, and theta (positive
  // towards -x, cartpole_params.h) falls fast.
  EXPECT_LT(plant.state().theta_dot, -1.0);
}

TEST(TruthEndStops, APushedCartStaysWithinAMillimetreOfTheStopAndComesToRest) {
  BulletPlant plant(kBody, Friction{}, BulletIntegrator::kRk4, stops(0.2, 0.5));
  plant.reset({0.0, 0.0, kPi, 0.0});
  double beyond = 0.0;
  for (int k = 0; k < 3000; ++k) {
    plant.step({20.0, 0.0}, kDt);
    beyond = std::max(beyond, plant.state().x - 0.2);
  }
  EXPECT_LE(beyond, 1e-3);
  EXPECT_NEAR(plant.state().x_dot, 0.0, 1e-6);  // resting against the stop
  EXPECT_GE(plant.impacts().count, 1u);
  // Bounces slower than kMinImpactSpeed are resting contact, not impacts:
  // the bounces die out (e = 0.5 from ~2.7 m/s: a handful).
  EXPECT_LT(plant.impacts().count, 10u);
}

TEST(TruthEndStops, ResetForgetsTheImpacts) {
  BulletPlant plant(kBody, Friction{}, BulletIntegrator::kRk4, stops(0.1, 0.5));
  plant.reset({0.0, 1.0, kPi, 0.0});
  rebound_after_first_impact(plant, 1000);
  ASSERT_EQ(plant.impacts().count, 1u);
  plant.reset({0.0, 0.0, kPi, 0.0});
  EXPECT_EQ(plant.impacts().count, 0u);
  EXPECT_EQ(plant.impacts().max_speed, 0.0);
}

// Relative energy change over the step of the first impact, e = 1.
double elastic_impact_energy_error(double dt) {
  BulletPlant plant(kBody, Friction{}, BulletIntegrator::kRk4, stops(0.2, 1.0));
  plant.reset({0.0, 0.8, 0.4, 1.0});
  const double e0 = plant.model().energy(plant.state());
  double before = e0;
  for (long k = 0; k < std::lround(1.0 / dt) && plant.impacts().count == 0; ++k) {
    before = plant.model().energy(plant.state());
    plant.step({0.0, 0.0}, dt);
  }
  EXPECT_EQ(plant.impacts().count, 1u);
  EXPECT_NEAR(before, e0, 1e-9 * std::abs(e0));  // no loss before the impact
  return std::abs(plant.model().energy(plant.state()) - before) / std::abs(e0);
}

TEST(TruthEndStops, AnElasticImpactKeepsTheEnergyOfTheWholeBodyToFirstOrderInDt) {
  // e = 1 on the joint: the impulse reverses the cart's joint rate and,
  // through the multibody, changes the pole's. The impulse is computed with
  // the step's start configuration and lands within the step, so the
  // energy is kept to O(dt): measured 2.4e-4 at 1 ms, and ten times less at
  // a tenth of the step.
  const double coarse = elastic_impact_energy_error(1e-3);
  const double fine = elastic_impact_energy_error(1e-4);
  EXPECT_LT(coarse, 1e-3);
  EXPECT_LT(fine, coarse / 5.0);
}

TEST(TruthEndStops, AnElasticBumperKeepsACoastingCartGoingForEver) {
  // The pole held to the cart by pivot friction: the cart-pole bounces
  // between the stops at its starting speed. The stop and the pivot's
  // friction are solved together by Bullet's sequential impulses (10
  // iterations), so each impact keeps the speed to ~2e-6 (measured), not to
  // round-off.
  EngineTruth e = stops(0.1, 1.0);
  e.pivot_coulomb = 50.0;
  BulletPlant plant(kBody, Friction{}, BulletIntegrator::kRk4, e);
  plant.reset({0.0, 0.5, kPi, 0.0});
  for (int k = 0; k < 5000; ++k) plant.step({0.0, 0.0}, kDt);
  EXPECT_GE(plant.impacts().count, 10u);
  EXPECT_NEAR(std::abs(plant.state().x_dot), 0.5, 1e-4);
}

TEST(TruthEndStops, ThePlantSaysItHasEndStopsOnlyWhenItDoes) {
  EXPECT_FALSE(BulletPlant(kBody, Friction{}, BulletIntegrator::kRk4).has_end_stops());
  EXPECT_TRUE(BulletPlant(kBody, Friction{}, BulletIntegrator::kRk4, stops(0.5, 0.5)).has_end_stops());
}

TEST(TruthEndStops, ARestitutionOutsideZeroToOneIsRefused) {
  EXPECT_THROW(BulletPlant(kBody, Friction{}, BulletIntegrator::kRk4, stops(0.5, 1.5)), std::invalid_argument);
  EXPECT_THROW(BulletPlant(kBody, Friction{}, BulletIntegrator::kRk4, stops(0.5, -0.1)), std::invalid_argument);
}

}  // namespace
}  // namespace cartpole
