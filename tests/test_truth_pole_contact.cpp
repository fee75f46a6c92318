// The pole against the rail (truth.pole_contact): Bullet contact between the
// pole's capsules and a static box pivot_height below the pivot.
#include <cmath>

#include <gtest/gtest.h>

#include "cartpole/plant/bullet_plant.h"

namespace cartpole {
namespace {

const CartPoleParams kBody{1.0, 0.1, 0.5, 9.81};

EngineTruth contact(double pivot_height) {
  EngineTruth e;
  e.pole_contact = true;
  e.pivot_height = pivot_height;
  e.cart_coulomb = e.cart_static = 1e9;  // the cart held
  return e;
}

double fall(BulletPlant& plant, double start, int steps, double* deepest) {
  plant.reset({0.0, 0.0, start, 0.0});
  *deepest = start;
  for (int k = 0; k < steps; ++k) {
    plant.step({0.0, 0.0}, 1e-3);
    *deepest = std::max(*deepest, plant.state().theta);
  }
  return plant.state().theta;
}

TEST(TruthPoleContact, AFallingPoleRestsOnTheRailWhereItsTipTouches) {
  for (double h : {0.1, 0.25}) {
    BulletPlant plant(kBody, Friction{}, BulletIntegrator::kRk4, contact(h));
    double deepest = 0.0;
    const double end = fall(plant, 0.05, 3000, &deepest);
    const double rest = std::acos(-(h - BulletPlant::kPoleRadius) / kBody.pole_length);
    EXPECT_NEAR(end, rest, 2e-3) << "pivot_height " << h;
    EXPECT_LT(deepest, rest + 0.02) << "pivot_height " << h;
    EXPECT_NEAR(plant.state().theta_dot, 0.0, 1e-3);
  }
}

TEST(TruthPoleContact, WithoutContactThePoleSwingsThroughTheRail) {
  EngineTruth none = contact(0.1);
  none.pole_contact = false;
  BulletPlant plant(kBody, Friction{}, BulletIntegrator::kRk4, none);
  double deepest = 0.0;
  fall(plant, 0.05, 3000, &deepest);
  EXPECT_GT(deepest, 3.0);  // past hanging
}

TEST(TruthPoleContact, AFlexiblePoleRestsOnTheRailToo) {
  EngineTruth e = contact(0.1);
  e.pole_segments = 2;
  e.pole_bending_hz = 10.0;
  BulletPlant plant(kBody, Friction{}, BulletIntegrator::kRk4, e);
  double deepest = 0.0;
  const double end = fall(plant, 0.05, 4000, &deepest);
  // The bent pole sags onto the rail: the pivot segment rests between the
  // rigid pole's angle and horizontal-plus.
  EXPECT_LT(end, 2.5);
  EXPECT_GT(end, 1.5);
  EXPECT_LT(plant.pole_tip_position().z(), -0.1 + 0.02);
  EXPECT_GT(plant.pole_tip_position().z(), -0.1 - 0.005);
}

}  // namespace
}  // namespace cartpole
