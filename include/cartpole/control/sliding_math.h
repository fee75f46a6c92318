#pragma once
// Small nonlinear functions shared by the sliding-mode laws.

#include <cmath>

namespace cartpole {

// sign(x) with sign(0) = 0.
[[nodiscard]] inline double sign(double x) { return (x > 0.0) - (x < 0.0); }

// sig^a(x) = |x|^a sign(x): the odd extension of x^a (eqs. 17, 19).
[[nodiscard]] inline double sig_pow(double x, double a) { return std::pow(std::abs(x), a) * sign(x); }

// sat(x) = x for |x| <= 1, sign(x) otherwise (eq. 21).
[[nodiscard]] inline double sat(double x) { return x > 1.0 ? 1.0 : (x < -1.0 ? -1.0 : x); }

// The nominal input gain with its magnitude raised to at least b_floor > 0:
// b(x) = 0 at |theta| = pi/2, where u = -b^-1(...) of (6) and (21) is
// undefined. Returns b itself when |b| >= b_floor, else sign(b) b_floor
// (b = 0 counts as positive). `regularized` tells which.
[[nodiscard]] inline double regularized_gain(double b, double b_floor, bool& regularized) {
  regularized = std::abs(b) < b_floor;
  if (!regularized) return b;
  return b < 0.0 ? -b_floor : b_floor;
}

}  // namespace cartpole
