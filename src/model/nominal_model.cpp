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

double NominalModel::f(double theta, double theta_dot) const {
  if (kind_ == NominalKind::kDoubleIntegrator) return 0.0;
  const double sin_t = std::sin(theta);
  const double cos_t = std::cos(theta);
  const double numerator =
      params_.gravity * sin_t -
      params_.pole_mass * params_.half_length() * theta_dot * theta_dot * cos_t * sin_t /
          params_.total_mass();
  return numerator / denominator(params_, cos_t);  // (32)
}

double NominalModel::b(double theta) const {
  if (kind_ == NominalKind::kDoubleIntegrator) return 1.0;
  const double cos_t = std::cos(theta);
  const double paper_b = cos_t / denominator(params_, cos_t);  // (32)
  return kind_ == NominalKind::kPaper ? paper_b : paper_b / params_.total_mass();
}

}  // namespace cartpole
