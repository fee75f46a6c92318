#include "cartpole/analysis/statistics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cartpole::analysis {

namespace {

void check(const std::vector<double>& values, double p, const char* what) {
  if (values.empty()) throw std::invalid_argument(std::string(what) + " of an empty sample");
  if (!(p >= 0.0 && p <= 1.0)) throw std::invalid_argument(std::string(what) + ": probability outside [0, 1]");
}

}  // namespace

double percentile(std::vector<double> values, double p) {
  check(values, p, "percentile");
  std::sort(values.begin(), values.end());
  const double h = static_cast<double>(values.size() - 1) * p;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  if (lo + 1 >= values.size()) return values.back();
  return values[lo] + (h - static_cast<double>(lo)) * (values[lo + 1] - values[lo]);
}

double median(std::vector<double> values) { return percentile(std::move(values), 0.5); }

double cvar_upper(std::vector<double> values, double alpha) {
  check(values, alpha, "cvar");
  if (alpha >= 1.0) throw std::invalid_argument("cvar: alpha must be below 1");
  std::sort(values.begin(), values.end(), std::greater<>());
  const double n = static_cast<double>(values.size());
  double m = (1.0 - alpha) * n;  // tail mass in samples
  // (1 - 0.9) * 10 is 0.9999999999999998 in binary: snap to whole samples.
  if (std::abs(m - std::round(m)) < 1e-9 * std::max(1.0, m)) m = std::round(m);
  double sum = 0.0;
  double weight = 0.0;
  for (double v : values) {
    const double w = std::min(1.0, m - weight);
    if (w <= 0.0) break;
    sum += w * v;
    weight += w;
  }
  return sum / weight;
}

}  // namespace cartpole::analysis
