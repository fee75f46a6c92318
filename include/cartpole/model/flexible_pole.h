#pragma once
// A flexible pole as N rigid segments (docs/truth.md, "Flexible pole").
//
// The pole of length L = 2l and mass m_p (plus a tip mass m_t at its end) is
// cut into N equal uniform rods of length a = L / N. Segment 1 hangs on the
// pivot (the encoder's joint); segment i >= 2 hangs on a revolute joint at
// r_i = (i - 1) a from the pivot, with a torque spring-damper
//   tau_i = -k q_i - c q_i_dot                                       [N m]
// on its relative angle q_i. Every joint has the same k, as the joints of a
// uniform beam cut into equal pieces (k = EI / a).
//
// Stiffness from the first bending frequency f_1 [Hz]. Clamp the pivot,
// switch gravity off and linearize about the straight pole: the N - 1
// spring angles obey M q_ddot + k q = 0 with (i, j = 2..N)
//   M_ij = rho int_{max(r_i, r_j)}^{L} (s - r_i)(s - r_j) ds + m_t (L - r_i)(L - r_j),
// rho = m_p / L: the kinetic energy of the transverse motion s -> sum_i q_i
// (s - r_i) over the points beyond joint i (a thin rod's rotary inertia is
// that integral). The modes are omega^2 = k / mu for the eigenvalues mu of M,
// so the first (lowest) mode is set by the largest mu:
//   k = (2 pi f_1)^2 mu_max.
// Damping: c = 2 zeta k / omega_1, proportional to the stiffness, so mode 1
// has damping ratio zeta and mode n has zeta omega_n / omega_1.
// Gravity shifts the frequency of the upright pole slightly; f_1 is the
// structural frequency defined above, which validate measures.
//
// Time step. The plant holds each torque over a step of dt and evaluates the
// spring at the middle of the step, tau = -k (q + beta dt q_dot), with
// beta = 1/2 for an integrator that moves q with the step's start velocity
// (RK4) and beta = 0 for one that moves it with the new velocity
// (semi-implicit Euler): either way a linear spring's one-step map has
// determinant 1, so the step neither pumps nor drains its energy. The map is
// stable while omega_max dt < 2; the plant asks omega_max dt <= 1 and the
// explicit damping zeta omega_max^2 dt / omega_1 <= 1 (max_bending_hz).

#include <Eigen/Core>

#include "cartpole/model/pole_body.h"

namespace cartpole {

struct FlexiblePoleSpec {
  int segments = 1;            // N; 1 = rigid
  double bending_hz = 0.0;     // f_1 [Hz], > 0 when N > 1
  double damping_ratio = 0.0;  // zeta of mode 1
};

// The segment chain of one pole.
struct FlexiblePole {
  PoleBody body;  // the whole pole: m_p, L, m_t
  int segments = 1;
  double stiffness = 0.0;       // k [N m/rad]
  double damping = 0.0;         // c [N m s/rad]
  double omega_first = 0.0;     // omega_1 [rad/s]
  double omega_highest = 0.0;   // omega_max [rad/s]

  // Segment i (0-based): {m_p / N, a, m_t on the last one only}.
  [[nodiscard]] PoleBody segment(int i) const { return body.segment(i, segments); }
  // a = L / N [m].
  [[nodiscard]] double segment_length() const { return segment(0).length; }
};

// M of the header for N segments (size N - 1; empty for N = 1) [kg m^2].
[[nodiscard]] Eigen::MatrixXd clamped_bending_mass_matrix(const PoleBody& body, int segments);
// The body and spec must keep the truth's rules (plant/truth_rules.h, the
// one place they are checked): segments >= 1, masses and length finite and
// > 0, tip mass >= 0 and, for N > 1, bending_hz finite and > 0 and
// damping_ratio in [0, 1].
[[nodiscard]] FlexiblePole make_flexible_pole(const PoleBody& body, const FlexiblePoleSpec& spec);
// The largest f_1 [Hz] that a step of dt [s] resolves (header, "Time step");
// +infinity for a rigid pole.
[[nodiscard]] double max_bending_hz(const PoleBody& body, int segments, double damping_ratio, double dt);

}  // namespace cartpole
