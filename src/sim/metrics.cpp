#include "cartpole/sim/metrics.h"

#include <cmath>

namespace cartpole {

Metrics compute_metrics(const Trajectory& tr, double duration, double settle_band) {
  Metrics m;
  const std::size_t n = tr.rows();
  if (n == 0) return m;
  const auto& t = tr.column(Column::kT);
  const auto& theta = tr.column(Column::kTheta);
  const auto& ref = tr.column(Column::kThetaRef);
  const auto& u = tr.column(Column::kU);
  const auto& delta = tr.column(Column::kDelta);
  // The estimation metrics need a controller signal named "delta_hat".
  const std::vector<double>* delta_hat_column = tr.column_named("delta_hat");

  double tail_sq = 0.0;
  std::size_t tail_n = 0;
  const auto& lumped = tr.column(Column::kDeltaLumped);
  double delta_sq = 0.0, lumped_sq = 0.0;
  std::size_t delta_n = 0, lumped_n = 0;
  std::optional<std::size_t> last_outside;
  for (std::size_t k = 0; k < n; ++k) {
    const double e1 = theta[k] - ref[k];
    const double ae = std::abs(e1);
    const double period = k + 1 < n ? t[k + 1] - t[k] : 0.0;
    m.iae += ae * period;
    m.ise += e1 * e1 * period;
    m.itae += t[k] * ae * period;
    if (std::isfinite(u[k])) {
      m.u_energy += u[k] * u[k] * period;
      m.max_abs_u = std::max(m.max_abs_u, std::abs(u[k]));
      if (k > 0 && std::isfinite(u[k - 1])) m.u_total_variation += std::abs(u[k] - u[k - 1]);
    }
    if (!(ae < settle_band)) last_outside = k;
    if (t[k] >= 0.5 * duration) {
      tail_sq += e1 * e1;
      ++tail_n;
      m.max_abs_e1_tail = tail_n == 1 ? ae : std::max(m.max_abs_e1_tail, ae);
    }
    const double delta_hat = delta_hat_column != nullptr ? (*delta_hat_column)[k] : NAN;
    if (t[k] >= 1.0 && !std::isnan(delta_hat)) {
      const double err = delta[k] - delta_hat;
      delta_sq += err * err;
      ++delta_n;
      if (!std::isnan(lumped[k])) {
        lumped_sq += (lumped[k] - delta_hat) * (lumped[k] - delta_hat);
        ++lumped_n;
      }
    }
  }
  if (!last_outside) {
    m.settling_time = t[0];
  } else if (*last_outside + 1 < n) {
    m.settling_time = t[*last_outside + 1];
  }
  if (tail_n > 0) m.rms_e1_tail = std::sqrt(tail_sq / static_cast<double>(tail_n));
  m.horizon = t[n - 1];
  if (delta_n > 0) m.delta_rms_error = std::sqrt(delta_sq / static_cast<double>(delta_n));
  if (lumped_n > 0) m.lumped_delta_rms_error = std::sqrt(lumped_sq / static_cast<double>(lumped_n));
  return m;
}

}  // namespace cartpole
