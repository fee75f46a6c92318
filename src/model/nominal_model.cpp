#include "cartpole/model/nominal_model.h"

#include <cmath>

namespace cartpole {

std::string_view to_string(NominalKind kind) {
  switch (kind) {
    case NominalKind::kPaper: return "paper";
    case NominalKind::kExact: return "exact";
    case NominalKind::kDoubleIntegrator: return "double-integrator";
  }
  return "?";
}

NominalModel::NominalModel(NominalKind kind, const CartPoleParams& params)
    : kind_(kind), params_(params) {}

// l (4/3 - m_p cos^2 x1 / (m_c + m_p)): the common denominator of eq. (32).
static double denominator(const CartPoleParams& p, double cos_t) {
  return p.half_length() * (4.0 / 3.0 - p.pole_mass * cos_t * cos_t / p.total_mass());
}

// g sin x1 - m_p l x2^2 cos x1 sin x1 / (m_c + m_p): the numerator of f in (32).
static double f_numerator(const CartPoleParams& p, double sin_t, double cos_t, double theta_dot) {
  return p.gravity * sin_t - p.pole_mass * p.half_length() * theta_dot * theta_dot * cos_t * sin_t / p.total_mass();
}

// b from cos x1 / denominator: the paper's (32), or the exact gain.
static double gain(NominalKind kind, const CartPoleParams& p, double paper_b) {
  return kind == NominalKind::kPaper ? paper_b : paper_b / p.total_mass();
}

double NominalModel::f(double theta, double theta_dot) const {
  if (kind_ == NominalKind::kDoubleIntegrator) return 0.0;
  const double cos_t = std::cos(theta);
  return f_numerator(params_, std::sin(theta), cos_t, theta_dot) / denominator(params_, cos_t);  // (32)
}

double NominalModel::b(double theta) const {
  if (kind_ == NominalKind::kDoubleIntegrator) return 1.0;
  const double cos_t = std::cos(theta);
  return gain(kind_, params_, cos_t / denominator(params_, cos_t));  // (32)
}

NominalTerms NominalModel::terms(double theta, double theta_dot) const {
  if (kind_ == NominalKind::kDoubleIntegrator) return {0.0, 1.0};
  const double sin_t = std::sin(theta);
  const double cos_t = std::cos(theta);
  const double d = denominator(params_, cos_t);
  return {f_numerator(params_, sin_t, cos_t, theta_dot) / d, gain(kind_, params_, cos_t / d)};  // (32)
}

}  // namespace cartpole
