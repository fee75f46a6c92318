// The pole's mass properties (model/pole_body.h) against values computed by
// hand, and a pole cut into segments against the continuous one.
#include <gtest/gtest.h>

#include "cartpole/model/exact_model.h"
#include "cartpole/model/flexible_pole.h"
#include "cartpole/model/pole_body.h"

namespace cartpole {
namespace {

TEST(PoleBody, TheRodAloneIsTheUniformRodOfTheTextbook) {
  // m = 0.1 kg, L = 0.5 m: S = m L/2 = 0.025, J = m L^2/3 = 1/120,
  // d = L/2, I = m L^2/12 = 1/480.
  const PoleBody rod{0.1, 0.5, 0.0};
  EXPECT_EQ(rod.mass(), 0.1);
  EXPECT_DOUBLE_EQ(rod.first_moment(), 0.025);
  EXPECT_DOUBLE_EQ(rod.hinge_inertia(), 1.0 / 120.0);
  EXPECT_EQ(rod.com_distance(), 0.25);
  EXPECT_DOUBLE_EQ(rod.com_inertia(), 1.0 / 480.0);
  EXPECT_DOUBLE_EQ(rod.gravity_moment(9.81), 0.025 * 9.81);
}

TEST(PoleBody, ATipMassAddsAPointMassAtTheFarEnd) {
  // m = 0.1, L = 0.5, m_t = 0.05: M = 0.15, S = 0.025 + 0.025 = 0.05,
  // J = 1/120 + 0.05 * 0.25 = 1/48, d = S / M = 1/3,
  // I = J - M d^2 = 1/48 - 1/60 = 1/240.
  const PoleBody pole{0.1, 0.5, 0.05};
  EXPECT_DOUBLE_EQ(pole.mass(), 0.15);
  EXPECT_DOUBLE_EQ(pole.first_moment(), 0.05);
  EXPECT_DOUBLE_EQ(pole.hinge_inertia(), 1.0 / 48.0);
  EXPECT_DOUBLE_EQ(pole.com_distance(), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(pole.com_inertia(), 1.0 / 240.0);
}

TEST(PoleBody, SegmentsSumToTheContinuousPole) {
  // Segment i hangs on a hinge r = i a from the pivot; about the pivot its
  // first moment is S_i + m_i r and its inertia J_i + 2 r S_i + m_i r^2.
  const PoleBody pole{0.1, 0.6, 0.03};
  for (const int n : {1, 2, 3, 7}) {
    double mass = 0.0, moment = 0.0, inertia = 0.0;
    for (int i = 0; i < n; ++i) {
      const PoleBody seg = pole.segment(i, n);
      const double r = i * seg.length;
      EXPECT_DOUBLE_EQ(seg.length, pole.length / n);
      EXPECT_EQ(seg.tip_mass, i + 1 == n ? pole.tip_mass : 0.0);
      mass += seg.mass();
      moment += seg.first_moment() + seg.mass() * r;
      inertia += seg.hinge_inertia() + 2.0 * r * seg.first_moment() + seg.mass() * r * r;
    }
    EXPECT_NEAR(mass, pole.mass(), 1e-15) << n;
    EXPECT_NEAR(moment, pole.first_moment(), 1e-15) << n;
    EXPECT_NEAR(inertia, pole.hinge_inertia(), 1e-15) << n;
  }
}

TEST(PoleBody, TheExactModelAndTheFlexiblePoleReadTheSameBody) {
  const CartPoleParams p{1.0, 0.1, 0.5, 9.81};
  const ExactModel model(p, {}, 0.05);
  const Eigen::Matrix2d m = model.mass_matrix(0.0);
  EXPECT_DOUBLE_EQ(m(0, 0), 1.15);
  EXPECT_DOUBLE_EQ(m(0, 1), -0.05);
  EXPECT_DOUBLE_EQ(m(1, 1), 1.0 / 48.0);
  const FlexiblePole flexible = make_flexible_pole(model.pole(), {4, 5.0, 0.02});
  EXPECT_DOUBLE_EQ(flexible.segment_length(), 0.125);
  EXPECT_DOUBLE_EQ(flexible.segment(0).mass(), 0.025);
  EXPECT_DOUBLE_EQ(flexible.segment(3).mass(), 0.075);
}

}  // namespace
}  // namespace cartpole
