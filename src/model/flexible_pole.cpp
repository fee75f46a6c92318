#include "cartpole/model/flexible_pole.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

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

void check_body(double pole_mass, double pole_length, double tip_mass, int segments) {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (segments < 1 || !positive(pole_mass) || !positive(pole_length) || !std::isfinite(tip_mass) ||
      tip_mass < 0.0) {
    throw std::invalid_argument("flexible pole: segments = " + std::to_string(segments) + ", pole_mass = " +
                                std::to_string(pole_mass) + " kg, pole_length = " + std::to_string(pole_length) +
                                " m, tip_mass = " + std::to_string(tip_mass) +
                                " kg; allowed: segments >= 1, mass and length > 0, tip mass >= 0");
  }
}

// Eigenvalues mu of M, ascending.
Eigen::VectorXd mass_eigenvalues(double pole_mass, double pole_length, double tip_mass, int segments) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(
      clamped_bending_mass_matrix(pole_mass, pole_length, tip_mass, segments), Eigen::EigenvaluesOnly);
  return solver.eigenvalues();
}

}  // namespace

Eigen::MatrixXd clamped_bending_mass_matrix(double pole_mass, double pole_length, double tip_mass,
                                            int segments) {
  check_body(pole_mass, pole_length, tip_mass, segments);
  const int n = segments - 1;
  const double a = pole_length / segments;
  const double rho = pole_mass / pole_length;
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

FlexiblePole make_flexible_pole(double pole_mass, double pole_length, double tip_mass,
                                const FlexiblePoleSpec& spec) {
  check_body(pole_mass, pole_length, tip_mass, spec.segments);
  FlexiblePole pole;
  pole.segments = spec.segments;
  pole.segment_length = pole_length / spec.segments;
  pole.segment_mass = pole_mass / spec.segments;
  if (spec.segments == 1) return pole;
  if (!(std::isfinite(spec.bending_hz) && spec.bending_hz > 0.0) ||
      !(std::isfinite(spec.damping_ratio) && spec.damping_ratio >= 0.0)) {
    throw std::invalid_argument("flexible pole: bending_hz = " + std::to_string(spec.bending_hz) +
                                " Hz, damping_ratio = " + std::to_string(spec.damping_ratio) +
                                "; allowed: bending_hz > 0, damping_ratio >= 0");
  }
  const Eigen::VectorXd mu = mass_eigenvalues(pole_mass, pole_length, tip_mass, spec.segments);
  pole.omega_first = 2.0 * std::numbers::pi * spec.bending_hz;
  pole.stiffness = pole.omega_first * pole.omega_first * mu(mu.size() - 1);
  pole.omega_highest = std::sqrt(pole.stiffness / mu(0));
  pole.damping = 2.0 * spec.damping_ratio * pole.stiffness / pole.omega_first;
  return pole;
}

double max_bending_hz(double pole_mass, double pole_length, double tip_mass, int segments, double damping_ratio,
                      double dt) {
  check_body(pole_mass, pole_length, tip_mass, segments);
  if (segments == 1) return std::numeric_limits<double>::infinity();
  const Eigen::VectorXd mu = mass_eigenvalues(pole_mass, pole_length, tip_mass, segments);
  // omega_max = omega_1 / r with r = sqrt(mu_min / mu_max), whatever k is.
  const double r = std::sqrt(mu(0) / mu(mu.size() - 1));
  double omega = kMaxOmegaDt * r / dt;
  // zeta omega_max^2 dt / omega_1 = zeta omega_1 dt / r^2.
  if (damping_ratio > 0.0) omega = std::min(omega, kMaxDampingDt * r * r / (damping_ratio * dt));
  return omega / (2.0 * std::numbers::pi);
}

}  // namespace cartpole
