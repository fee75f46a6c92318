#include "cartpole/sim/metrics.h"

#include <cmath>

namespace cartpole {

MetricsAccumulator::MetricsAccumulator(double duration, double settle_band, std::optional<std::size_t> delta_hat)
    : duration_(duration), settle_band_(settle_band), delta_hat_(delta_hat) {}

void MetricsAccumulator::add(const Trajectory& tr, std::size_t k, double t_next) {
  const double t = tr.get(k, Column::kT);
  const double e1 = tr.get(k, Column::kTheta) - tr.get(k, Column::kThetaRef);
  const double ae = std::abs(e1);
  const double u = tr.get(k, Column::kU);
  const double period = std::isnan(t_next) ? 0.0 : t_next - t;
  if (rows_ == 0) t_first_ = t;
  t_last_ = t;
  m_.iae += ae * period;
  m_.ise += e1 * e1 * period;
  m_.itae += t * ae * period;
  if (std::isfinite(u)) {
    m_.u_energy += u * u * period;
    m_.max_abs_u = std::max(m_.max_abs_u, std::abs(u));
    if (rows_ > 0 && std::isfinite(u_previous_)) m_.u_total_variation += std::abs(u - u_previous_);
  }
  u_previous_ = u;
  if (!(ae < settle_band_)) {
    ever_outside_ = true;
    settled_at_ = std::isnan(t_next) ? std::nullopt : std::optional<double>(t_next);
  }
  if (t >= 0.5 * duration_) {
    tail_sq_ += e1 * e1;
    ++tail_n_;
    m_.max_abs_e1_tail = tail_n_ == 1 ? ae : std::max(m_.max_abs_e1_tail, ae);
  }
  const double delta_hat = delta_hat_ ? tr.column(*delta_hat_)[k] : NAN;
  if (t >= 1.0 && !std::isnan(delta_hat)) {
    const double err = tr.get(k, Column::kDelta) - delta_hat;
    delta_sq_ += err * err;
    ++delta_n_;
    const double lumped = tr.get(k, Column::kDeltaLumped);
    if (!std::isnan(lumped)) {
      lumped_sq_ += (lumped - delta_hat) * (lumped - delta_hat);
      ++lumped_n_;
    }
  }
  ++rows_;
}

Metrics MetricsAccumulator::finish() const {
  Metrics m = m_;
  if (rows_ == 0) return m;
  m.settling_time = ever_outside_ ? settled_at_ : std::optional<double>(t_first_);
  if (tail_n_ > 0) m.rms_e1_tail = std::sqrt(tail_sq_ / static_cast<double>(tail_n_));
  m.horizon = t_last_;
  if (delta_n_ > 0) m.delta_rms_error = std::sqrt(delta_sq_ / static_cast<double>(delta_n_));
  if (lumped_n_ > 0) m.lumped_delta_rms_error = std::sqrt(lumped_sq_ / static_cast<double>(lumped_n_));
  return m;
}

Metrics compute_metrics(const Trajectory& tr, double duration, double settle_band) {
  MetricsAccumulator metrics(duration, settle_band, tr.find("delta_hat"));
  const std::size_t n = tr.rows();
  for (std::size_t k = 0; k < n; ++k) {
    metrics.add(tr, k, k + 1 < n ? tr.get(k + 1, Column::kT) : NAN);
  }
  return metrics.finish();
}

}  // namespace cartpole
