#pragma once
// Convergence-time bounds of AFTSMC-DO's ideal closed loop, from its gains.
//
// Reaching phase. With sigma = 0 in (19) the surface obeys
//   s_dot = -k1 sig^g1(s) - k2 sig^g2(s),   0 < g1 < 1 < g2.
// V = |s| gives V_dot = -k1 V^g1 - k2 V^g2, and the time from s(0) to 0 is
//   T_s(s0) = int_0^|s0| ds / (k1 s^g1 + k2 s^g2),
// finite for every s0 and bounded uniformly (fixed time):
//   sup T_s = int_0^inf ds / (k1 s^g1 + k2 s^g2)          (reach_sup)
//          <= 1/(k1 (1 - g1)) + 1/(k2 (g2 - 1))           (reach_standard)
// (drop the k2 term on s < 1 and the k1 term on s > 1; Polyakov 2012).
//
// Sliding phase. On s = 0, (17) gives with r = p/q > 1
//   e1_dot = -alpha1 e1 - alpha2 sig^r(e1).
// Both exponents are >= 1: near 0 the linear term wins and |e1| decays like
// exp(-alpha1 t). e1 does NOT reach 0 in finite time, let alone fixed time;
// the origin is exponentially stable. What holds uniformly is entry into a
// band |e1| <= eps: since r > 1 the integral converges at infinity and
//   T_e(eps) = int_eps^inf de / (alpha1 e + alpha2 e^r)    (band_time)
// bounds the time to enter the band from ANY e1, growing like
// ln(1/eps)/alpha1 as eps -> 0. For r = 3/2:
//   T_e(eps) = (2/alpha1) ln((alpha1 + alpha2 sqrt(eps)) / (alpha2 sqrt(eps))).
//
// Hence the ideal closed loop enters the settle band within
//   T(eps) <= sup T_s + T_e(eps)   for every initial condition
// (practical fixed-time convergence to the band), but the paper's claim that
// e1, e2 -> 0 in fixed time does not follow from (17): that needs an exponent
// below 1 in the surface, e.g. s = e2 + alpha1 sig^a(e1) + alpha2 sig^r(e1)
// with 0 < a < 1 < r. The proof (26)-(31) only shows V_dot < 0, which gives
// neither finite nor fixed time. With the observer the loop is
// s_dot = -k1 sig^g1(s) - k2 sig^g2(s) + sigma with |sigma| <= |Delta_tilde|,
// so s reaches a neighbourhood of 0 whose size shrinks with the estimation error.

#include "cartpole/control/aftsmc_do.h"

namespace cartpole::analysis {

struct FixedTimeBound {
  double reach_standard = 0.0;  // 1/(k1(1-g1)) + 1/(k2(g2-1)) [s]
  double reach_sup = 0.0;       // sup over s(0) of T_s [s]
  double band = 0.0;            // settle band eps on |e1| [rad]
  double band_time = 0.0;       // T_e(eps) [s]
  double total_standard = 0.0;  // reach_standard + band_time [s]
  double total_sup = 0.0;       // reach_sup + band_time [s]
  double tail_rate = 0.0;       // alpha1: |e1| ~ exp(-alpha1 t) near 0 [1/s]
};

// Needs k1, k2, alpha1, alpha2 > 0, 0 < gamma1 < 1 < gamma2, p > q > 0 and band > 0.
[[nodiscard]] FixedTimeBound fixed_time_bound(const AftsmcDoParams& gains, double band);
// T_s(s0): the ideal time for |s| to go from |s0| to 0 [s].
[[nodiscard]] double reaching_time(const AftsmcDoParams& gains, double s0);
// On s = 0: the time for |e1| to go from |e0| down to `band` (0 if inside) [s].
[[nodiscard]] double band_entry_time(const AftsmcDoParams& gains, double e0, double band);

}  // namespace cartpole::analysis
