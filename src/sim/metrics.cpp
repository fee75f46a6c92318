#include "cartpole/sim/metrics.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace cartpole {

double wrapped_angle_error(double a, double b) {
  const double e = std::remainder(a - b, 2.0 * std::numbers::pi);  // [-pi, pi]
  return e == -std::numbers::pi ? std::numbers::pi : e;
}

bool pole_fell(Task task, const Metrics& m) {
  if (task == Task::kSwingUp) return m.final_abs_e1 >= std::numbers::pi / 2;
  return m.max_abs_e1_tail >= std::numbers::pi / 2;  // NaN (no tail) compares false
}

MetricsAccumulator::MetricsAccumulator(const MetricsSetup& setup) : setup_(setup) {}

void MetricsAccumulator::add(const Trajectory& tr, std::size_t k, double t_next) {
  constexpr double kHalfPi = std::numbers::pi / 2;
  const double t = tr.get(k, Column::kT);
  const double theta = tr.get(k, Column::kTheta);
  const double e1 = wrapped_angle_error(theta, tr.get(k, Column::kThetaRef));
  const double ae = std::abs(e1);
  const double u = tr.get(k, Column::kU);
  const double x = tr.get(k, Column::kX);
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
  if (std::isfinite(x)) {
    m_.max_abs_x = std::max(m_.max_abs_x.value_or(0.0), std::abs(x));
    last_x_ = x;
  }
  if (std::abs(wrapped_angle_error(theta, 0.0)) < kHalfPi) upright_time_ += period;
  if (setup_.task != Task::kSwingUp && !m_.time_to_fall && ae >= kHalfPi) m_.time_to_fall = t;
  m_.final_abs_e1 = ae;
  if (!(ae < setup_.settle_band)) {
    ever_outside_ = true;
    settled_at_ = std::isnan(t_next) ? std::nullopt : std::optional<double>(t_next);
  }
  if (t >= 0.5 * setup_.duration) {
    tail_sq_ += e1 * e1;
    ++tail_n_;
    m_.max_abs_e1_tail = tail_n_ == 1 ? ae : std::max(m_.max_abs_e1_tail, ae);
  }
  const double delta_hat = setup_.delta_hat ? tr.column(*setup_.delta_hat)[k] : NAN;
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
  if (std::isfinite(last_x_)) m.final_abs_x = std::abs(last_x_);
  if (m.max_abs_x && setup_.track_half_length > 0.0) m.track_margin = setup_.track_half_length - *m.max_abs_x;
  if (t_last_ > t_first_) m.upright_fraction = upright_time_ / (t_last_ - t_first_);
  return m;
}

Metrics compute_metrics(const Trajectory& tr, const MetricsSetup& setup) {
  MetricsSetup with_signal = setup;
  with_signal.delta_hat = tr.find("delta_hat");
  MetricsAccumulator metrics(with_signal);
  const std::size_t n = tr.rows();
  for (std::size_t k = 0; k < n; ++k) {
    metrics.add(tr, k, k + 1 < n ? tr.get(k + 1, Column::kT) : NAN);
  }
  return metrics.finish();
}

Metrics compute_metrics(const Trajectory& tr, double duration, double settle_band) {
  MetricsSetup setup;
  setup.duration = duration;
  setup.settle_band = settle_band;
  return compute_metrics(tr, setup);
}

}  // namespace cartpole
