#pragma once
// The mean of a sample with its confidence interval, for statistics over
// seeds (compare --seeds N) and the claims judged on them.
//
//   mean_interval(x, level): the sample mean, the sample standard deviation
//   s (divisor n - 1) and the two-sided Student-t confidence interval of the
//   mean, mean -/+ t_{(1+level)/2, n-1} s / sqrt(n) (Boost.Math's Student t
//   quantile), the standard interval for the mean of independent samples of
//   a roughly normal quantity. One value has no spread: s = 0 and the
//   interval is the value itself (no claim of confidence). A sample with a
//   non-finite value has that mean (+inf, -inf or NaN), s = NaN and the
//   interval [mean, mean]. Throws std::invalid_argument on an empty sample
//   or a level outside (0, 1).

#include <cstddef>
#include <vector>

namespace cartpole {

struct MeanInterval {
  std::size_t n = 0;
  double mean = 0.0;
  double sd = 0.0;  // sample standard deviation, divisor n - 1; 0 for n = 1
  double lo = 0.0;  // the confidence interval of the mean
  double hi = 0.0;
  double level = 0.95;
};

[[nodiscard]] MeanInterval mean_interval(const std::vector<double>& values, double level = 0.95);

}  // namespace cartpole
