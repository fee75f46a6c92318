#pragma once
// Order statistics of a sample, for sweep summaries. All functions take the
// values by copy (they sort) and throw std::invalid_argument on an empty
// sample or a probability outside [0, 1].
//
//   percentile(x, p): linear interpolation between closest ranks (Hyndman &
//     Fan type 7, the default of numpy and R): with x sorted ascending and
//     h = (n - 1) p, the result is x[floor h] + (h - floor h)(x[floor h + 1] - x[floor h]).
//   median(x) = percentile(x, 0.5).
//   cvar_upper(x, alpha): conditional value at risk of the upper tail (large
//     = bad), the Rockafellar-Uryasev CVaR_alpha = VaR + E[(X - VaR)+] / (1 - alpha)
//     of the empirical distribution. For n equally weighted samples it is the
//     mean of the largest m = (1 - alpha) n values, the boundary value counted
//     with the fractional weight m - floor(m). alpha in [0, 1); alpha -> 1
//     gives the maximum.

#include <vector>

namespace cartpole::analysis {

[[nodiscard]] double percentile(std::vector<double> values, double p);
[[nodiscard]] double median(std::vector<double> values);
[[nodiscard]] double cvar_upper(std::vector<double> values, double alpha);

}  // namespace cartpole::analysis
