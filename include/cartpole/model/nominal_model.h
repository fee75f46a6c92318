#pragma once
// The controllers' nominal model x1_ddot = f(x) + b(x) u (paper eq. 1, 32),
// with x1 = theta, x2 = theta_dot and u the cart force.
//
//   f(x) = (g sin x1 - m_p l x2^2 cos x1 sin x1 / (m_c+m_p))
//          / (l (4/3 - m_p cos^2 x1 / (m_c+m_p)))                     (32)
//   b(x) = cos x1 / (l (4/3 - m_p cos^2 x1 / (m_c+m_p)))             (32, "paper")
//   b(x) = cos x1 / ((m_c+m_p) l (4/3 - m_p cos^2 x1 / (m_c+m_p)))   ("exact")
//
// The paper's b lacks the 1/(m_c+m_p) factor of the rigid-body equations;
// with m_c + m_p = 1.1 kg the paper's gain is 1.1x the true one. Both are kept
// selectable so a run can measure what that mismatch costs.

#include <string_view>

#include "cartpole/model/cartpole_params.h"

namespace cartpole {

// kDoubleIntegrator: f = 0, b = 1, the plant class where the fixed-time
// theory of Section III applies without a state-dependent gain.
enum class NominalKind { kPaper, kExact, kDoubleIntegrator };

// f(x) and b(x) at one state.
struct NominalTerms {
  double f = 0.0;  // [rad/s^2]
  double b = 0.0;  // [rad/(s^2 N)]
};

[[nodiscard]] std::string_view to_string(NominalKind kind);

class NominalModel {
 public:
  NominalModel(NominalKind kind, const CartPoleParams& params);

  [[nodiscard]] NominalKind kind() const { return kind_; }
  [[nodiscard]] const CartPoleParams& params() const { return params_; }
  // f(x) of eq. (32) [rad/s^2].
  [[nodiscard]] double f(double theta, double theta_dot) const;
  // b(x) of eq. (32), or the exact gain [rad/(s^2 N)].
  [[nodiscard]] double b(double theta) const;
  // Both, with sin x1, cos x1 and the denominator evaluated once (the
  // controllers and the loop's lumped-Delta column need both each period);
  // the same numbers as f() and b().
  [[nodiscard]] NominalTerms terms(double theta, double theta_dot) const;

 private:
  NominalKind kind_;
  CartPoleParams params_;
};

}  // namespace cartpole
