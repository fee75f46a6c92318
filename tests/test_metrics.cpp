// Metrics against hand-computed values on a small trajectory.
#include <algorithm>
#include <cmath>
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
    EXPECT_TRUE(m.lower_is_better) << m.key << ": the sweeps' worst is the maximum";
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

}  // namespace
}  // namespace cartpole
