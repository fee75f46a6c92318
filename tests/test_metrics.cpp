// Metrics against hand-computed values on a small trajectory.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cartpole/sim/metric_table.h"
#include "cartpole/sim/metrics.h"

namespace cartpole {
namespace {

Trajectory make(const std::vector<double>& e1, const std::vector<double>& u) {
  Trajectory tr;
  for (std::size_t k = 0; k < e1.size(); ++k) {
    const std::size_t r = tr.add_row();
    tr.set(r, Column::kT, 0.5 * static_cast<double>(k));
    tr.set(r, Column::kTheta, 1.0 + e1[k]);
    tr.set(r, Column::kThetaRef, 1.0);
    tr.set(r, Column::kU, u[k]);
    tr.set(r, Column::kDelta, 0.0);
  }
  return tr;
}

TEST(Metrics, HandComputedSmallTrajectory) {
  // t = 0, 0.5, 1, 1.5, 2; e1 = 0.4, -0.2, 0.01, -0.005, 0.001; u = 1, -1, 2, 2, 0.
  const Trajectory tr = make({0.4, -0.2, 0.01, -0.005, 0.001}, {1, -1, 2, 2, 0});
  const Metrics m = compute_metrics(tr, 2.0, 0.02);
  EXPECT_NEAR(m.iae, 0.5 * (0.4 + 0.2 + 0.01 + 0.005), 1e-15);
  EXPECT_NEAR(m.ise, 0.5 * (0.16 + 0.04 + 0.0001 + 0.000025), 1e-15);
  EXPECT_NEAR(m.itae, 0.5 * (0.0 + 0.5 * 0.2 + 1.0 * 0.01 + 1.5 * 0.005), 1e-15);
  ASSERT_TRUE(m.settling_time.has_value());
  EXPECT_DOUBLE_EQ(*m.settling_time, 1.0);  // |e1| < 0.02 from t = 1 on
  // Tail t >= 1: e1 = 0.01, -0.005, 0.001.
  EXPECT_NEAR(m.rms_e1_tail, std::sqrt((1e-4 + 2.5e-5 + 1e-6) / 3.0), 1e-15);
  EXPECT_NEAR(m.max_abs_e1_tail, 0.01, 1e-12);
  EXPECT_EQ(m.max_abs_u, 2.0);
  EXPECT_NEAR(m.u_energy, 0.5 * (1 + 1 + 4 + 4), 1e-15);
  EXPECT_EQ(m.u_total_variation, 2.0 + 3.0 + 0.0 + 2.0);
  EXPECT_FALSE(m.delta_rms_error.has_value());
}

TEST(Metrics, NeverSettlesWhenTheLastSampleIsOutside) {
  const Metrics m = compute_metrics(make({0.0, 0.0, 0.5}, {0, 0, 0}), 1.0, 0.02);
  EXPECT_FALSE(m.settling_time.has_value());
}

TEST(MetricTable, EachKeyOnceFoundByKeyAndInIdOrder) {
  std::vector<std::string> seen;
  for (std::size_t i = 0; i < metric_table().size(); ++i) {
    const MetricInfo& m = metric_table()[i];
    EXPECT_EQ(static_cast<std::size_t>(m.id), i) << m.key;
    EXPECT_EQ(&metric_info(m.id), &m) << m.key;
    EXPECT_EQ(find_metric(m.key), &m) << m.key;
    EXPECT_EQ(std::count(seen.begin(), seen.end(), m.key), 0) << m.key << " is listed twice";
    seen.emplace_back(m.key);
    EXPECT_NE(std::string(m.unit), "") << m.key;
    EXPECT_NE(std::string(m.meaning), "") << m.key;
  }
  EXPECT_EQ(find_metric("settle_band"), nullptr);  // a setting beside the metrics, not one of them
  EXPECT_EQ(find_metric(""), nullptr);
}

TEST(MetricTable, ValuesAreTheComputedMetricsEmptyWhereTheyDoNotApply) {
  // A run planned for 10 s that stopped at t = 2: no tail (t >= 5), no estimate.
  const Trajectory tr = make({0.4, -0.2, 0.01, -0.005, 0.001}, {1, -1, 2, 2, 0});
  const Metrics m = compute_metrics(tr, 10.0, 0.02);
  const auto value = [&m](MetricId id) { return metric_info(id).value(m); };
  EXPECT_EQ(value(MetricId::kIae), m.iae);
  EXPECT_EQ(value(MetricId::kSettlingTime), 1.0);
  EXPECT_EQ(value(MetricId::kMaxAbsU), 2.0);
  EXPECT_EQ(value(MetricId::kUTotalVariation), 7.0);
  EXPECT_FALSE(value(MetricId::kRmsE1Tail).has_value());
  EXPECT_FALSE(value(MetricId::kMaxAbsE1Tail).has_value());
  EXPECT_FALSE(value(MetricId::kDeltaRmsError).has_value());
  EXPECT_FALSE(value(MetricId::kLumpedDeltaRmsError).has_value());
}

constexpr double kPi = std::numbers::pi;

// Rows every 0.5 s with the given theta, theta_ref = 0 and x.
Trajectory make_cart(const std::vector<double>& theta, const std::vector<double>& x) {
  Trajectory tr;
  for (std::size_t k = 0; k < theta.size(); ++k) {
    const std::size_t r = tr.add_row();
    tr.set(r, Column::kT, 0.5 * static_cast<double>(k));
    tr.set(r, Column::kTheta, theta[k]);
    tr.set(r, Column::kThetaRef, 0.0);
    tr.set(r, Column::kX, x[k]);
    tr.set(r, Column::kU, 0.0);
  }
  return tr;
}

TEST(Metrics, AnglesAreWrappedToMinusPiPi) {
  EXPECT_DOUBLE_EQ(wrapped_angle_error(2.0 * kPi, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(wrapped_angle_error(kPi, 0.0), kPi);
  EXPECT_DOUBLE_EQ(wrapped_angle_error(-kPi, 0.0), kPi);  // (-pi, pi]: -pi is pi
  EXPECT_NEAR(wrapped_angle_error(0.1, 2.0 * kPi - 0.1), 0.2, 1e-12);
  EXPECT_NEAR(wrapped_angle_error(-3.0 * kPi + 0.25, 0.0), kPi + 0.25 - 2.0 * kPi, 1e-12);
}

TEST(Metrics, ASwingUpEndingAtTwoPiIsSettledWithNoTailError) {
  // Hanging at pi, one turn up to 2 pi and held there: e1 = pi, pi/2, ~0, ~0, ~0.
  MetricsSetup setup;
  setup.duration = 2.0;
  setup.task = Task::kSwingUp;
  const Trajectory tr = make_cart({kPi, 1.5 * kPi, 2.0 * kPi + 0.01, 2.0 * kPi - 0.005, 2.0 * kPi},
                                  {0.0, 0.0, 0.0, 0.0, 0.0});
  const Metrics m = compute_metrics(tr, setup);
  ASSERT_TRUE(m.settling_time.has_value());
  EXPECT_DOUBLE_EQ(*m.settling_time, 1.0);
  EXPECT_NEAR(m.rms_e1_tail, std::sqrt((1e-4 + 2.5e-5 + 0.0) / 3.0), 1e-12);
  EXPECT_NEAR(m.iae, 0.5 * (kPi + 0.5 * kPi + 0.01 + 0.005), 1e-12);
  EXPECT_FALSE(m.time_to_fall.has_value());  // a swing-up starts down: it does not fall
  // Upright (|wrap(theta)| < pi/2) from t = 1 to the end: 1 s of the 2 s covered.
  ASSERT_TRUE(m.upright_fraction.has_value());
  EXPECT_DOUBLE_EQ(*m.upright_fraction, 0.5);
}

TEST(Metrics, CartAndFallMetricsByHand) {
  // Balancing on a 1 m half-track: theta 0.1, 0.4, 1.6 (> pi/2: fell at t = 1), 3.0, -3.2;
  // x = 0, -0.3, 0.7, 0.9, -0.4.
  MetricsSetup setup;
  setup.duration = 2.0;
  setup.task = Task::kBalance;
  setup.track_half_length = 1.0;
  const Trajectory tr = make_cart({0.1, 0.4, 1.6, 3.0, -3.2}, {0.0, -0.3, 0.7, 0.9, -0.4});
  const Metrics m = compute_metrics(tr, setup);
  EXPECT_DOUBLE_EQ(m.max_abs_x.value(), 0.9);
  EXPECT_DOUBLE_EQ(m.final_abs_x.value(), 0.4);
  EXPECT_NEAR(m.track_margin.value(), 0.1, 1e-15);
  EXPECT_DOUBLE_EQ(m.time_to_fall.value(), 1.0);
  // Upright over [0, 0.5) and [0.5, 1): 1 s of 2 s; the last row has no period.
  EXPECT_DOUBLE_EQ(m.upright_fraction.value(), 0.5);
  // e1 wrapped: 0.1, 0.4, 1.6, 3.0, 2 pi - 3.2 (the last has no period).
  EXPECT_NEAR(m.iae, 0.5 * (0.1 + 0.4 + 1.6 + 3.0), 1e-12);
  EXPECT_NEAR(m.max_abs_e1_tail, 2.0 * kPi - 3.2, 1e-12);  // tail t >= 1: 1.6, 3.0, 2 pi - 3.2 = 3.083
  EXPECT_FALSE(m.end_stop_impacts.has_value());  // the rows do not know the end stops: the rollout adds them
  // The same rows as a tracking task of theta_ref = 0 fall at the same time.
  setup.task = Task::kTrack;
  EXPECT_DOUBLE_EQ(compute_metrics(tr, setup).time_to_fall.value(), 1.0);
  // An endless track has no margin; a plant without a cart (x NaN) has no cart metrics.
  setup.track_half_length = 0.0;
  EXPECT_FALSE(compute_metrics(tr, setup).track_margin.has_value());
  const Metrics no_cart = compute_metrics(make({0.4, 0.0}, {0, 0}), setup);
  EXPECT_FALSE(no_cart.max_abs_x.has_value());
  EXPECT_FALSE(no_cart.final_abs_x.has_value());
  EXPECT_FALSE(no_cart.track_margin.has_value());
}

TEST(Metrics, APoleThatNeverFallsHasNoTimeToFallAndIsUprightThroughout) {
  MetricsSetup setup;
  setup.task = Task::kBalance;
  const Metrics m = compute_metrics(make_cart({0.3, -0.2, 0.1}, {0.0, 0.0, 0.0}), setup);
  EXPECT_FALSE(m.time_to_fall.has_value());
  EXPECT_DOUBLE_EQ(m.upright_fraction.value(), 1.0);
}

TEST(Metrics, PoleFellByTheTaskMeasure) {
  MetricsSetup setup;
  setup.duration = 2.0;
  // Upright tasks (t = 0, 0.5, 1, 1.5, 2; the tail is t >= 1): |e1| >= pi/2 in
  // the tail is a fall; past pi/2 while catching the pole, before the tail, is not.
  const Trajectory caught = make_cart({0.1, 1.6, 0.5, 0.1, 0.0}, {0.0, 0.0, 0.0, 0.0, 0.0});
  const Trajectory lost = make_cart({0.1, 0.3, 0.5, 1.6, 0.2}, {0.0, 0.0, 0.0, 0.0, 0.0});
  for (const Task task : {Task::kTrack, Task::kBalance}) {
    setup.task = task;
    EXPECT_FALSE(pole_fell(task, compute_metrics(caught, setup)));
    EXPECT_TRUE(compute_metrics(caught, setup).time_to_fall.has_value());  // the metric still says when
    EXPECT_TRUE(pole_fell(task, compute_metrics(lost, setup)));
  }
  // A swing-up passes pi/2 on its way up: only how it ends counts.
  setup.task = Task::kSwingUp;
  const Metrics up = compute_metrics(make_cart({kPi, 1.5 * kPi, 2.0 * kPi + 0.01}, {0.0, 0.0, 0.0}), setup);
  EXPECT_NEAR(up.final_abs_e1, 0.01, 1e-12);
  EXPECT_FALSE(pole_fell(Task::kSwingUp, up));
  const Metrics down = compute_metrics(make_cart({kPi, 1.5 * kPi, 2.0 * kPi - kPi / 2}, {0.0, 0.0, 0.0}), setup);
  EXPECT_TRUE(pole_fell(Task::kSwingUp, down));  // |e1| = pi/2 at the end: not upright
}

}  // namespace
}  // namespace cartpole
