#include "cartpole/model/flexible_pole.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <Eigen/Eigenvalues>

namespace cartpole {

namespace {

// Explicit-step bounds of the header: omega_max dt and the damping term.
constexpr double kMaxOmegaDt = 1.0;
constexpr double kMaxDampingDt = 1.0;

// int_c^L (s - r_i)(s - r_j) ds.
double moment_integral(double c, double length, double ri, double rj) {
  const auto antiderivative = [ri, rj](double s) {
    return s * s * s / 3.0 - (ri + rj) * s * s / 2.0 + ri * rj * s;
  };
  return antiderivative(length) - antiderivative(c);
}

// Eigenvalues mu of M, ascending.
Eigen::VectorXd mass_eigenvalues(const PoleBody& body, int segments) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(clamped_bending_mass_matrix(body, segments),
                                                              Eigen::EigenvaluesOnly);
  return solver.eigenvalues();
}

}  // namespace

Eigen::MatrixXd clamped_bending_mass_matrix(const PoleBody& body, int segments) {
  const double pole_length = body.length;
  const double tip_mass = body.tip_mass;
  const int n = segments - 1;
  const double a = body.segment(0, segments).length;
  const double rho = body.rod_mass / pole_length;
  Eigen::MatrixXd m(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double ri = a * (i + 1);  // joint i + 2 of the header
      const double rj = a * (j + 1);
      m(i, j) = rho * moment_integral(std::max(ri, rj), pole_length, ri, rj) +
                tip_mass * (pole_length - ri) * (pole_length - rj);
    }
  }
  return m;
}

FlexiblePole make_flexible_pole(const PoleBody& body, const FlexiblePoleSpec& spec) {
  FlexiblePole pole;
  pole.body = body;
  pole.segments = spec.segments;
  if (spec.segments == 1) return pole;
  const Eigen::VectorXd mu = mass_eigenvalues(body, spec.segments);
  pole.omega_first = 2.0 * std::numbers::pi * spec.bending_hz;
  pole.stiffness = pole.omega_first * pole.omega_first * mu(mu.size() - 1);
  pole.omega_highest = std::sqrt(pole.stiffness / mu(0));
  pole.damping = 2.0 * spec.damping_ratio * pole.stiffness / pole.omega_first;
  return pole;
}

double max_bending_hz(const PoleBody& body, int segments, double damping_ratio, double dt) {
  if (segments == 1) return std::numeric_limits<double>::infinity();
  const Eigen::VectorXd mu = mass_eigenvalues(body, segments);
  // omega_max = omega_1 / r with r = sqrt(mu_min / mu_max), whatever k is.
  const double r = std::sqrt(mu(0) / mu(mu.size() - 1));
  double omega = kMaxOmegaDt * r / dt;
  // zeta omega_max^2 dt / omega_1 = zeta omega_1 dt / r^2.
  if (damping_ratio > 0.0) omega = std::min(omega, kMaxDampingDt * r * r / (damping_ratio * dt));
  return omega / (2.0 * std::numbers::pi);
}

}  // namespace cartpole
