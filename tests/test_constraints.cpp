// The constraint report against values computed by hand from a short trajectory.
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "cartpole/sim/constraint_monitor.h"

namespace cartpole {
namespace {

struct Row {
  double x, x_dot, theta, theta_dot, u;
};

// Rows every 0.1 s.
ConstraintReport monitor(const Constraints& c, const std::vector<Row>& rows) {
  Trajectory tr;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const std::size_t r = tr.add_row();
    tr.set(r, Column::kT, 0.1 * static_cast<double>(k));
    tr.set(r, Column::kX, rows[k].x);
    tr.set(r, Column::kXDot, rows[k].x_dot);
    tr.set(r, Column::kTheta, rows[k].theta);
    tr.set(r, Column::kThetaDot, rows[k].theta_dot);
    tr.set(r, Column::kU, rows[k].u);
  }
  ConstraintMonitor m(c);
  for (std::size_t k = 0; k < tr.rows(); ++k) m.add(tr, k, k + 1 < tr.rows() ? tr.get(k + 1, Column::kT) : NAN);
  return m.report();
}

TEST(Constraints, EachBoundCountsPeriodsTimeAndTheLargestViolationByHand) {
  Constraints c;
  c[Bound::kX] = 0.5;
  c[Bound::kXDot] = 1.0;
  c[Bound::kTheta] = 0.3;
  c[Bound::kThetaDot] = 2.0;
  c[Bound::kU] = 5.0;
  c[Bound::kDu] = 40.0;  // N/s: 4 N in one 0.1 s period
  const ConstraintReport r = monitor(c, {
                                            {0.0, 0.0, 0.1, 0.0, 0.0},
                                            {0.6, 1.5, -0.4, 1.0, 3.0},   // x by 0.1, x_dot by 0.5, theta by 0.1
                                            {0.55, 0.5, 0.2, -2.5, 8.0},  // x by 0.05, theta_dot by 0.5, u by 3, du 50 N/s
                                            {-0.7, 0.2, 0.0, 0.0, 2.0},   // x by 0.2 (the last row: no period), du 60 N/s
                                        });
  EXPECT_EQ(r[Bound::kX].periods, 3u);
  EXPECT_NEAR(r[Bound::kX].time, 0.2, 1e-12);
  EXPECT_NEAR(r[Bound::kX].largest, 0.2, 1e-12);
  EXPECT_EQ(r[Bound::kXDot].periods, 1u);
  EXPECT_NEAR(r[Bound::kXDot].time, 0.1, 1e-12);
  EXPECT_NEAR(r[Bound::kXDot].largest, 0.5, 1e-12);
  EXPECT_EQ(r[Bound::kTheta].periods, 1u);
  EXPECT_NEAR(r[Bound::kTheta].largest, 0.1, 1e-12);
  EXPECT_EQ(r[Bound::kThetaDot].periods, 1u);
  EXPECT_NEAR(r[Bound::kThetaDot].largest, 0.5, 1e-12);
  EXPECT_EQ(r[Bound::kU].periods, 1u);
  EXPECT_NEAR(r[Bound::kU].largest, 3.0, 1e-12);
  EXPECT_EQ(r[Bound::kDu].periods, 2u);  // 30, 50, 60 N/s against 40
  EXPECT_NEAR(r[Bound::kDu].time, 0.1, 1e-12);
  EXPECT_NEAR(r[Bound::kDu].largest, 20.0, 1e-9);
}

TEST(Constraints, AnUnsetBoundMeasuresNothingAndThetaIsWrapped) {
  Constraints c;
  c[Bound::kTheta] = 0.2;
  // theta = 2 pi + 0.1 is 0.1 from upright: inside the bound.
  const ConstraintReport r = monitor(c, {{5.0, 5.0, 2.0 * std::numbers::pi + 0.1, 9.0, 100.0},
                                         {5.0, 5.0, 0.0, 9.0, -100.0}});
  EXPECT_EQ(r[Bound::kTheta].periods, 0u);
  EXPECT_EQ(r[Bound::kTheta].largest, 0.0);
  for (Bound b : {Bound::kX, Bound::kXDot, Bound::kThetaDot, Bound::kU, Bound::kDu}) {
    EXPECT_EQ(r[b].bound, 0.0);
    EXPECT_EQ(r[b].periods, 0u);
  }
}

TEST(Constraints, NoCartViolatesNoCartBound) {
  Constraints c;
  c[Bound::kX] = 0.1;
  const ConstraintReport r = monitor(c, {{NAN, NAN, 0.0, 0.0, 0.0}, {NAN, NAN, 0.0, 0.0, 0.0}});
  EXPECT_EQ(r[Bound::kX].periods, 0u);
}

}  // namespace
}  // namespace cartpole
