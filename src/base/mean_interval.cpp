#include "cartpole/base/mean_interval.h"

#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include <boost/math/distributions/students_t.hpp>

namespace cartpole {

MeanInterval mean_interval(const std::vector<double>& values, double level) {
  if (values.empty()) throw std::invalid_argument("mean_interval of an empty sample");
  if (!(level > 0.0 && level < 1.0)) throw std::invalid_argument("mean_interval: level outside (0, 1)");
  MeanInterval out;
  out.n = values.size();
  out.level = level;
  const double n = static_cast<double>(values.size());
  out.mean = std::accumulate(values.begin(), values.end(), 0.0) / n;
  out.lo = out.hi = out.mean;
  if (!std::isfinite(out.mean)) {
    out.sd = std::numeric_limits<double>::quiet_NaN();
    return out;
  }
  if (values.size() == 1) return out;
  double ss = 0.0;
  for (double v : values) ss += (v - out.mean) * (v - out.mean);
  out.sd = std::sqrt(ss / (n - 1.0));
  const boost::math::students_t t(n - 1.0);
  const double half = boost::math::quantile(t, 0.5 + 0.5 * level) * out.sd / std::sqrt(n);
  out.lo = out.mean - half;
  out.hi = out.mean + half;
  return out;
}

}  // namespace cartpole
