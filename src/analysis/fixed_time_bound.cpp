#include "cartpole/analysis/fixed_time_bound.h"

#include <cmath>
#include <functional>
#include <limits>

namespace cartpole::analysis {

namespace {

constexpr double kTailTolerance = 1e-12;  // [s], each neglected tail
constexpr double kStep = 2e-3;            // Simpson step in ln(s)

// Simpson's rule of g(x) on [a, b] with about (b - a) / kStep intervals.
double simpson(const std::function<double(double)>& g, double a, double b) {
  if (!(b > a)) return 0.0;
  std::size_t n = static_cast<std::size_t>(std::ceil((b - a) / kStep));
  if (n % 2 == 1) ++n;
  n = std::max<std::size_t>(n, 2);
  const double h = (b - a) / static_cast<double>(n);
  double sum = g(a) + g(b);
  for (std::size_t i = 1; i < n; ++i) sum += (i % 2 == 1 ? 4.0 : 2.0) * g(a + h * static_cast<double>(i));
  return sum * h / 3.0;
}

// int_lo^hi ds / (c1 s^a1 + c2 s^a2) with a1 <= 1 <= a2 ... , over ln s so the
// integrand e^x / (c1 e^{a1 x} + c2 e^{a2 x}) is smooth and decays at both ends.
// lo = 0 and hi = inf are allowed when the matching exponent makes the
// integral converge (a1 < 1 at 0, a2 > 1 at infinity); the neglected tails
// are added in closed form from the dominant term.
double rate_integral(double c1, double a1, double c2, double a2, double lo, double hi) {
  const auto g = [=](double x) {
    return 1.0 / (c1 * std::exp((a1 - 1.0) * x) + c2 * std::exp((a2 - 1.0) * x));
  };
  double x_lo = 0.0, x_hi = 0.0, tail = 0.0;
  if (lo > 0.0) {
    x_lo = std::log(lo);
  } else {  // int_0^e^x_lo ~ e^{(1-a1) x_lo} / (c1 (1 - a1))
    x_lo = std::log(kTailTolerance * c1 * (1.0 - a1)) / (1.0 - a1);
    tail += std::exp((1.0 - a1) * x_lo) / (c1 * (1.0 - a1));
  }
  if (std::isfinite(hi)) {
    x_hi = std::log(hi);
  } else {  // int_e^x_hi^inf ~ e^{(1-a2) x_hi} / (c2 (a2 - 1))
    x_hi = std::log(kTailTolerance * c2 * (a2 - 1.0)) / (1.0 - a2);
    tail += std::exp((1.0 - a2) * x_hi) / (c2 * (a2 - 1.0));
  }
  if (std::isfinite(hi) && lo <= 0.0) x_lo = std::min(x_lo, x_hi);
  if (!std::isfinite(hi) && lo > 0.0) x_hi = std::max(x_hi, x_lo);
  return simpson(g, x_lo, x_hi) + tail;
}

}  // namespace

double reaching_time(const AftsmcDoParams& p, double s0) {
  const double s = std::abs(s0);
  if (s == 0.0) return 0.0;
  return rate_integral(p.k1, p.gamma1, p.k2, p.gamma2, 0.0, s);
}

double band_entry_time(const AftsmcDoParams& p, double e0, double band) {
  const double e = std::abs(e0);
  if (e <= band) return 0.0;
  return rate_integral(p.alpha1, 1.0, p.alpha2, p.p / p.q, band, e);
}

FixedTimeBound fixed_time_bound(const AftsmcDoParams& p, double band) {
  FixedTimeBound b;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  b.reach_standard = 1.0 / (p.k1 * (1.0 - p.gamma1)) + 1.0 / (p.k2 * (p.gamma2 - 1.0));
  b.reach_sup = rate_integral(p.k1, p.gamma1, p.k2, p.gamma2, 0.0, kInf);
  b.band = band;
  b.band_time = rate_integral(p.alpha1, 1.0, p.alpha2, p.p / p.q, band, kInf);
  b.total_standard = b.reach_standard + b.band_time;
  b.total_sup = b.reach_sup + b.band_time;
  b.tail_rate = p.alpha1;
  return b;
}

}  // namespace cartpole::analysis
