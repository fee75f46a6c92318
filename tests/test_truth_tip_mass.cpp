// A point mass at the pole tip (truth.tip_mass) in the Bullet plant, against
// hand-derived results for a rod (m_p, 2l) with a point mass m_t at its end.
//
// About the pivot the pole then has first moment S = m_p l + m_t 2l and
// inertia J = (4/3) m_p l^2 + m_t (2l)^2. Hanging (theta = pi + phi, cart
// free, no friction) and linearized, the cart equation (m_c+M) x'' + S phi''
// = 0 eliminates x'' from S x'' + J phi'' + S g phi = 0:
//   omega^2 = S g / (J - S^2 / (m_c + M)),   M = m_p + m_t.
// For m_c = 1, m_p = 0.1, 2l = 0.5, m_t = 0.05 kg: S = 0.05 kg m,
// J = 0.0208333 kg m^2, omega^2 = 26.2870 1/s^2, period 1.22549 s (by hand);
// without the tip mass omega^2 = 31.5834, period 1.11802 s.
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <gtest/gtest.h>

#include "cartpole/model/exact_model.h"
#include "cartpole/plant/analytic_plants.h"
#include "cartpole/plant/bullet_plant.h"

namespace cartpole {
namespace {

constexpr double kPi = std::numbers::pi;
const CartPoleParams kBody{1.0, 0.1, 0.5, 9.81};
constexpr double kDt = 1e-3;

BulletPlant with_tip(double tip_mass) {
  EngineTruth e;
  e.tip_mass = tip_mass;
  return BulletPlant(kBody, Friction{}, BulletIntegrator::kRk4, e);
}

// Mean period of phi = theta - pi from upward zero crossings over `seconds`.
double measured_period(BulletPlant& plant, double seconds) {
  plant.reset({0.0, 0.0, kPi + 0.01, 0.0});
  double previous = 0.01, first = -1.0, last = -1.0;
  int crossings = 0;
  for (int k = 1; k * kDt <= seconds; ++k) {
    plant.step({0.0, 0.0}, kDt);
    const double phi = plant.state().theta - kPi;
    if (previous < 0.0 && phi >= 0.0) {
      const double t = (k - 1 + previous / (previous - phi)) * kDt;  // linear interpolation
      if (first < 0.0) first = t;
      last = t;
      ++crossings;
    }
    previous = phi;
  }
  return (last - first) / (crossings - 1);
}

double hand_period(double tip_mass) {
  const double l = kBody.half_length(), two_l = kBody.pole_length;
  const double s = kBody.pole_mass * l + tip_mass * two_l;
  const double j = 4.0 / 3.0 * kBody.pole_mass * l * l + tip_mass * two_l * two_l;
  const double m = kBody.cart_mass + kBody.pole_mass + tip_mass;
  return 2.0 * kPi / std::sqrt(s * kBody.gravity / (j - s * s / m));
}

TEST(TruthTipMass, HangingPeriodIsTheRodWithAPointMass) {
  EXPECT_NEAR(hand_period(0.05), 1.22549, 1e-5);  // the header's hand computation
  EXPECT_NEAR(hand_period(0.0), 1.11802, 1e-5);
  BulletPlant tipped = with_tip(0.05);
  BulletPlant rod = with_tip(0.0);
  EXPECT_NEAR(measured_period(tipped, 10.0) / hand_period(0.05), 1.0, 1e-4);
  EXPECT_NEAR(measured_period(rod, 10.0) / hand_period(0.0), 1.0, 1e-4);
}

TEST(TruthTipMass, EnergyOfTheRodWithATipMassIsConserved) {
  // Bullet's link (merged mass, centre and parallel-axis inertia) against
  // ExactModel's S and J: any mismatch shows as energy drift on a large swing.
  BulletPlant plant = with_tip(0.08);
  const ExactModel model(kBody, Friction{}, 0.08);
  plant.reset({0.0, 0.3, 2.5, 0.0});
  const double e0 = model.energy(plant.state());
  double worst = 0.0;
  for (int k = 0; k < 5000; ++k) {
    plant.step({0.0, 0.0}, kDt);
    worst = std::max(worst, std::abs(model.energy(plant.state()) - e0));
  }
  EXPECT_LT(worst / std::abs(e0), 1e-9);
  // The rod-only energy is not conserved along the same motion: the tip matters.
  const ExactModel rod(kBody);
  plant.reset({0.0, 0.3, 2.5, 0.0});
  const double r0 = rod.energy(plant.state());
  double rod_worst = 0.0;
  for (int k = 0; k < 1000; ++k) {
    plant.step({0.0, 0.0}, kDt);
    rod_worst = std::max(rod_worst, std::abs(rod.energy(plant.state()) - r0));
  }
  EXPECT_GT(rod_worst / std::abs(r0), 1e-2);
}

TEST(TruthTipMass, TheExactPlantWithTheTipFollowsBullet) {
  // The tip mass is in the rigid-body equations too, so model and engine
  // agree to round-off (RK4 of the same equations in both).
  BulletPlant bullet = with_tip(0.05);
  ExactPlant exact(kBody, Friction{}, 0.05);
  const CartPoleState start{0.0, 0.5, 1.0, 2.0};
  bullet.reset(start);
  exact.reset(start);
  double worst = 0.0;
  for (int k = 0; k < 5000; ++k) {
    const PlantInput input{2.0 * std::sin(5.0 * k * kDt), 0.3};
    bullet.step(input, kDt);
    exact.step(input, kDt);
    worst = std::max(worst, std::abs(bullet.state().theta - exact.state().theta));
  }
  EXPECT_LT(worst, 1e-9);
}

TEST(TruthTipMass, TheTipStaysAtTheEndOfThePole) {
  BulletPlant plant = with_tip(0.05);
  plant.reset({0.2, 0.0, 0.3, 0.0});
  const Eigen::Vector3d tip = plant.pole_tip_position();
  EXPECT_NEAR(tip.x(), 0.2 - kBody.pole_length * std::sin(0.3), 1e-12);
  EXPECT_NEAR(tip.z(), kBody.pole_length * std::cos(0.3), 1e-12);
}

TEST(TruthTipMass, ZeroTipMassIsTheRodBitForBit) {
  BulletPlant a = with_tip(0.0);
  BulletPlant b(kBody, Friction{}, BulletIntegrator::kRk4);
  a.reset({0.0, 0.1, 0.4, -0.2});
  b.reset({0.0, 0.1, 0.4, -0.2});
  for (int k = 0; k < 500; ++k) {
    a.step({1.0, 0.5}, kDt);
    b.step({1.0, 0.5}, kDt);
  }
  EXPECT_EQ(a.state().theta, b.state().theta);
  EXPECT_EQ(a.state().x, b.state().x);
}

TEST(TruthTipMass, ANegativeTipMassIsRefused) {
  EXPECT_THROW(with_tip(-0.01), std::invalid_argument);
  EXPECT_THROW(with_tip(std::nan("")), std::invalid_argument);
}

}  // namespace
}  // namespace cartpole
