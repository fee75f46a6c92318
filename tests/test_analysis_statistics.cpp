// Order statistics and the reproducible random streams, against values
// computed by hand.
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "cartpole/analysis/sample_stream.h"
#include "cartpole/analysis/statistics.h"
#include "cartpole/base/mean_interval.h"
#include "cartpole/sim/disturbance.h"
#include "cartpole/sim/sensor.h"

namespace cartpole::analysis {
namespace {

TEST(Statistics, MedianOfOddAndEvenSamples) {
  // Sorted {1, 2, 3, 4, 7}: the middle value 3.
  EXPECT_DOUBLE_EQ(median({7, 1, 3, 2, 4}), 3.0);
  // Sorted {1, 2, 4, 8}: h = 3 * 0.5 = 1.5 -> 2 + 0.5 (4 - 2) = 3.
  EXPECT_DOUBLE_EQ(median({8, 4, 1, 2}), 3.0);
  EXPECT_DOUBLE_EQ(median({5}), 5.0);
}

TEST(Statistics, PercentileIsType7LinearInterpolation) {
  const std::vector<double> x = {10, 20, 30, 40, 50};  // n = 5
  // p95: h = 4 * 0.95 = 3.8 -> 40 + 0.8 (50 - 40) = 48.
  const double p95 = percentile(x, 0.95);
  std::printf("p95 of {10..50} = %.17g (hand: 48)\n", p95);
  EXPECT_NEAR(p95, 48.0, 1e-12);
  // p25: h = 1 -> 20 exactly; p0 and p1 are the extremes.
  EXPECT_DOUBLE_EQ(percentile(x, 0.25), 20.0);
  EXPECT_DOUBLE_EQ(percentile(x, 0.0), 10.0);
  EXPECT_DOUBLE_EQ(percentile(x, 1.0), 50.0);
  // p10 of {1, 2}: h = 0.1 -> 1.1.
  EXPECT_NEAR(percentile({2, 1}, 0.1), 1.1, 1e-15);
}

TEST(Statistics, CvarIsTheMeanOfTheWorstTail) {
  // 10 samples, alpha 0.9: the tail is one sample, the maximum.
  std::vector<double> ten = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  EXPECT_DOUBLE_EQ(cvar_upper(ten, 0.9), 10.0);
  // 20 samples 1..20: the mean of the worst two, (19 + 20) / 2 = 19.5.
  std::vector<double> twenty;
  for (int i = 1; i <= 20; ++i) twenty.push_back(i);
  const double c20 = cvar_upper(twenty, 0.9);
  std::printf("CVaR_0.9 of 1..20 = %.17g (hand: 19.5)\n", c20);
  EXPECT_NEAR(c20, 19.5, 1e-12);
  // 15 samples 1..15: tail mass 1.5 -> (15 + 0.5 * 14) / 1.5 = 14.666...
  std::vector<double> fifteen;
  for (int i = 1; i <= 15; ++i) fifteen.push_back(i);
  EXPECT_NEAR(cvar_upper(fifteen, 0.9), 22.0 / 1.5, 1e-12);
  // Fewer than 10 samples: the tail is less than one sample: the maximum.
  EXPECT_DOUBLE_EQ(cvar_upper({3, 1, 2}, 0.9), 3.0);
  // alpha 0: the mean.
  EXPECT_DOUBLE_EQ(cvar_upper({1, 2, 3, 6}, 0.0), 3.0);
}

TEST(Statistics, RejectsEmptySamplesAndBadProbabilities) {
  EXPECT_THROW((void)median({}), std::invalid_argument);
  EXPECT_THROW((void)percentile({1.0}, 1.5), std::invalid_argument);
  EXPECT_THROW((void)cvar_upper({1.0}, 1.0), std::invalid_argument);
}

TEST(SampleStream, UsesTheTop53BitsOfMt19937_64) {
  // Sample 0 of seed 7: the engine is seeded with splitmix64(7 + golden).
  SampleStream stream(7, 0);
  std::mt19937_64 engine(splitmix64(7 + 0x9E3779B97F4A7C15ULL));
  const double expected = static_cast<double>(engine() >> 11) * 0x1.0p-53;
  EXPECT_EQ(stream.uniform(0.0, 1.0), expected);
  // The first output of std::mt19937_64 with the default seed is fixed by the
  // standard: 14514284786278117030.
  std::mt19937_64 standard;
  EXPECT_EQ(standard(), 14514284786278117030ULL);
}

TEST(SampleStream, SameSeedAndIndexGiveTheSameDraws) {
  SampleStream a(3, 5), b(3, 5), c(3, 6);
  const double ua = a.uniform(-1, 1), ub = b.uniform(-1, 1), uc = c.uniform(-1, 1);
  EXPECT_EQ(ua, ub);
  EXPECT_NE(ua, uc);
  EXPECT_EQ(a.normal(0, 1), b.normal(0, 1));
}

// The documented stream: mt19937_64 seeded splitmix64(seed + 0x9E3779B97F4A7C15 (k + 1)),
// uniform01's top 53 bits, and the sensor noise's Box-Muller (one implementation).
TEST(SampleStream, IsTheDocumentedEngineWithTheSensorsBoxMuller) {
  SampleStream s(42, 2);
  std::mt19937_64 e(splitmix64(42 + 0x9E3779B97F4A7C15ULL * 3));
  EXPECT_EQ(s.uniform(2, 4), 2 + 2 * uniform01(e));
  for (int i = 0; i < 100; ++i) EXPECT_EQ(s.normal(1, 0.5), 1 + 0.5 * standard_normal(e));
}

TEST(SampleStream, MomentsAreRight) {
  // 20000 draws: mean and standard deviation within 4 standard errors.
  double su = 0, suu = 0, sn = 0, snn = 0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    SampleStream s(11, static_cast<std::uint64_t>(k));
    const double u = s.uniform(2.0, 4.0);
    const double z = s.normal(1.0, 0.5);
    ASSERT_GE(u, 2.0);
    ASSERT_LT(u, 4.0);
    su += u;
    suu += u * u;
    sn += z;
    snn += z * z;
  }
  const double mu = su / n, sdu = std::sqrt(suu / n - mu * mu);
  const double mn = sn / n, sdn = std::sqrt(snn / n - mn * mn);
  std::printf("uniform(2,4): mean %.4f (3), sd %.4f (%.4f); normal(1,0.5): mean %.4f, sd %.4f\n", mu, sdu,
              2.0 / std::sqrt(12.0), mn, sdn);
  EXPECT_NEAR(mu, 3.0, 4 * 0.577 / std::sqrt(n));
  EXPECT_NEAR(sdu, 2.0 / std::sqrt(12.0), 0.01);
  EXPECT_NEAR(mn, 1.0, 4 * 0.5 / std::sqrt(n));
  EXPECT_NEAR(sdn, 0.5, 0.01);
}

TEST(Statistics, MeanIntervalIsStudentTOnTheMean) {
  // {1, 2, 3, 4, 5}: mean 3, s = sqrt(10 / 4) = 1.5811; t(0.975, 4 dof) = 2.776445
  // (tables), half width 2.776445 * 1.5811 / sqrt(5) = 1.96324.
  const MeanInterval m = mean_interval({5, 1, 4, 2, 3});
  EXPECT_EQ(m.n, 5u);
  EXPECT_DOUBLE_EQ(m.mean, 3.0);
  EXPECT_NEAR(m.sd, std::sqrt(2.5), 1e-12);
  EXPECT_NEAR(m.lo, 3.0 - 1.96324, 1e-5);
  EXPECT_NEAR(m.hi, 3.0 + 1.96324, 1e-5);
  // Ten values, 9 dof: t(0.975, 9) = 2.262157; a 90 % interval uses t(0.95, 9) = 1.833113.
  std::vector<double> ten;
  for (int k = 0; k < 10; ++k) ten.push_back(k % 2 == 0 ? 1.0 : -1.0);  // mean 0, s = sqrt(10 / 9)
  EXPECT_NEAR(mean_interval(ten).hi, 2.262157 * std::sqrt(10.0 / 9.0) / std::sqrt(10.0), 1e-6);
  EXPECT_NEAR(mean_interval(ten, 0.90).hi, 1.833113 * std::sqrt(10.0 / 9.0) / std::sqrt(10.0), 1e-6);
  // One value: no spread, the interval is the value.
  const MeanInterval one = mean_interval({0.7});
  EXPECT_DOUBLE_EQ(one.sd, 0.0);
  EXPECT_DOUBLE_EQ(one.lo, 0.7);
  EXPECT_DOUBLE_EQ(one.hi, 0.7);
  // A never-settled seed (+inf) makes the mean infinite, with no interval around it.
  const MeanInterval inf = mean_interval({1.0, INFINITY});
  EXPECT_TRUE(std::isinf(inf.mean));
  EXPECT_TRUE(std::isinf(inf.lo));
  EXPECT_THROW((void)mean_interval({}), std::invalid_argument);
  EXPECT_THROW((void)mean_interval({1.0, 2.0}, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace cartpole::analysis
