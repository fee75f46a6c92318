// PID with computed-torque feed-forward: the command by hand, anti-windup,
// the outer cart loop, the entry, and the paper's tracking case.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "analytic_closed_loop.h"
#include "cartpole/control/pid.h"
#include "param_keys.h"

namespace cartpole {
namespace {

// theta = 0.3, theta_dot = -0.2 against x_d(0) of eq. (34): (1.75, 0, -3).
// Paper nominal (m_c = 1, m_p = 0.1, l = 0.25):
//   D = l (4/3 - m_p cos^2(0.3) / 1.1) = 0.31247..., f = 9.273452067244,
//   b = cos(0.3) / D = 3.056187945906
// With kp = 100, ki = 50, kd = 20, e = -1.45, e_dot = -0.2, I = 0:
//   u = (-9.273452 - 3 + 145 + 4) / 3.056188 = 44.737611152454
// and one period later (I = -1.45e-3): u + 50 * 1.45e-3 / b = 44.761333515504.
constexpr Observation kObs{0.0, 0.0, 0.0, 0.3, -0.2};
constexpr ReferenceSample kRef{1.75, 0.0, -3.0};

PidParams hand_params() {
  PidParams p;
  p.kp = 100.0;
  p.ki = 50.0;
  p.kd = 20.0;
  p.integral_band = 0.0;
  return p;
}

NominalModel paper_model() { return NominalModel(NominalKind::kPaper, CartPoleParams{}); }

TEST(Pid, CommandMatchesTheHandComputedValue) {
  const NominalModel model = paper_model();
  EXPECT_NEAR(model.f(0.3, -0.2), 9.27345206724423, 1e-12);
  EXPECT_NEAR(model.b(0.3), 3.0561879459058985, 1e-12);
  PidController pid(hand_params(), model);
  pid.reset(kObs, kRef);
  EXPECT_NEAR(pid.update(kObs, kRef, 1e-3), 44.737611152454186, 1e-10);
  EXPECT_NEAR(pid.update(kObs, kRef, 1e-3), 44.761333515503594, 1e-10);
  std::vector<double> values(pid.signals().size());
  pid.telemetry(values);
  EXPECT_NEAR(values[0], -1.45e-3, 1e-15);  // the I this command used
  EXPECT_EQ(values[1], 0.0);
  pid.reset(kObs, kRef);  // reset clears I
  EXPECT_NEAR(pid.update(kObs, kRef, 1e-3), 44.737611152454186, 1e-10);
}

TEST(Pid, IntegralIsFrozenOutsideTheBand) {
  PidParams p = hand_params();
  p.integral_band = 0.05;  // |e| = 1.45 is outside
  PidController pid(p, paper_model());
  pid.reset(kObs, kRef);
  const double first = pid.update(kObs, kRef, 1e-3);
  EXPECT_EQ(pid.update(kObs, kRef, 1e-3), first);
}

TEST(Pid, AntiWindupClampsAndFreezesOnlyWhenIntegratingWouldPushFurther) {
  PidParams p = hand_params();
  p.u_limit = 10.0;
  PidController pid(p, paper_model());
  std::vector<double> values(2);
  // e = -1.45 drives u = 44.7 > 10 and integrating e (with b > 0) raises u:
  // clamped, I frozen.
  pid.reset(kObs, kRef);
  EXPECT_EQ(pid.update(kObs, kRef, 1e-3), 10.0);
  EXPECT_EQ(pid.update(kObs, kRef, 1e-3), 10.0);
  pid.telemetry(values);
  EXPECT_EQ(values[0], 0.0);
  // e = +0.01 with a large reference acceleration: u is clamped high, but
  // integrating e lowers it, so I integrates.
  const ReferenceSample ahead{0.29, -0.2, 200.0};
  pid.reset(kObs, ahead);
  EXPECT_EQ(pid.update(kObs, ahead, 1e-3), 10.0);
  (void)pid.update(kObs, ahead, 1e-3);
  pid.telemetry(values);
  EXPECT_NEAR(values[0], 0.01e-3, 1e-15);
}

TEST(Pid, RegularizesBNearHalfPi) {
  const NominalModel model = paper_model();
  PidController pid(hand_params(), model);
  const double floor = 0.02 * std::abs(model.b(0.0));
  EXPECT_DOUBLE_EQ(pid.b_floor(), floor);
  EXPECT_EQ(pid.nominal_model()->kind(), NominalKind::kPaper);
  const Observation level{0.0, 0.0, 0.0, std::numbers::pi / 2, 0.0};
  const ReferenceSample ref{std::numbers::pi / 2, 0.0, 0.0};
  pid.reset(level, ref);
  const double u = pid.update(level, ref, 1e-3);
  EXPECT_TRUE(pid.b_regularized());
  EXPECT_NEAR(u, -model.f(std::numbers::pi / 2, 0.0) / floor, 1e-9);
  (void)pid.update(kObs, kRef, 1e-3);
  EXPECT_FALSE(pid.b_regularized());
}

TEST(Pid, OuterLoopShiftsTheReferenceByKxXPlusKxDotXDot) {
  PidParams p = hand_params();
  p.kx = 0.1;
  p.kx_dot = 0.2;
  PidController pid(p, paper_model());
  std::vector<double> values(2);
  const Observation off_centre{0.0, 0.2, 0.1, 0.3, -0.2};
  pid.reset(off_centre, kRef);
  const double u = pid.update(off_centre, kRef, 1e-3);
  pid.telemetry(values);
  EXPECT_NEAR(values[1], 0.1 * 0.2 + 0.2 * 0.1, 1e-15);
  // e = 0.3 - (1.75 + 0.04) = -1.49: u rises by kp * 0.04 / b.
  EXPECT_NEAR(u, 44.737611152454186 + 100.0 * 0.04 / 3.0561879459058985, 1e-10);

  const Observation far{0.0, 5.0, 0.0, 0.3, -0.2};
  (void)pid.update(far, kRef, 1e-3);
  pid.telemetry(values);
  EXPECT_EQ(values[1], p.shift_limit);

  const Observation no_cart{0.0, NAN, NAN, 0.3, -0.2};
  (void)pid.update(no_cart, kRef, 1e-3);
  pid.telemetry(values);
  EXPECT_EQ(values[1], 0.0);
}

TEST(Pid, OuterLoopBringsTheCartBackWhileHoldingThePoleUp) {
  // Upright hold from theta(0) = 0.2 on the rigid-body plant, no disturbance.
  // Without the outer loop the cart keeps the velocity the catch gave it;
  // with kx = 0.1 rad/m, kx_dot = 0.2 rad s/m (x_ddot ~ -g (kx x + kx_dot
  // x_dot): natural frequency 1 rad/s, damping ~1) it comes back to x = 0.
  test::LoopSetup s;
  s.initial.theta = 0.2;
  s.reference = constant_reference_entry();
  s.reference_params = ParamSet(ConstantReferenceParams{});
  s.disturbance = zero_disturbance_entry();
  s.disturbance_params = ParamSet{};
  s.duration = 20.0;
  s.tail_from = 15.0;
  PidController off(PidParams{}, paper_model());
  const test::LoopOutcome free_cart = test::run_loop(s, off);
  PidParams p;
  p.kx = 0.1;
  p.kx_dot = 0.2;
  PidController on(p, paper_model());
  const test::LoopOutcome held = test::run_loop(s, on);
  std::printf("outer loop off: final x %.3f m; on: final x %.2e m, max |x| %.3f m, tail |theta| %.2e rad\n",
              free_cart.final_x, held.final_x, held.max_abs_x, held.max_abs_theta_tail);
  ASSERT_TRUE(held.finite);
  EXPECT_GT(std::abs(free_cart.final_x), 1.0);
  EXPECT_LT(std::abs(held.final_x), 1e-2);
  EXPECT_LT(held.max_abs_theta_tail, 1e-2);
}

TEST(Pid, TracksThePaperReferenceUnderThePaperDisturbance) {
  // Paper nominal (b 1.1x the rigid-body gain), eq. (33) disturbance, eq. (34)
  // reference from theta(0) = 0.3, theta_dot(0) = -0.2.
  for (std::uint64_t seed : {0u, 1u, 2u}) {
    PidController pid(PidParams{}, paper_model());
    const test::LoopOutcome o = test::run_loop(test::paper_tracking_case(seed), pid);
    std::printf("pid seed %d: settling %.3f s (|e1| < 0.02), tail |e1| %.2e rad, max theta %.3f rad, max |u| %.1f N\n",
                static_cast<int>(seed), o.settling_time, o.max_abs_e1_tail, o.max_abs_theta, o.max_abs_u);
    ASSERT_TRUE(o.finite);
    EXPECT_LT(o.settling_time, 1.5);  // required < 3 s
    EXPECT_LT(o.max_abs_e1_tail, 5e-3);
    EXPECT_LT(o.max_abs_theta, std::numbers::pi / 2 - 0.05);  // never near b = 0
  }
}

TEST(Pid, EntryDescribesItsKeysAndChecksAcrossThem) {
  const ControllerEntry entry = pid_entry();
  EXPECT_EQ(entry.name, "pid");
  const test::KeyRecorder keys = test::record_keys(entry.params);
  EXPECT_EQ(keys.keys, (std::vector<std::string>{"kp", "ki", "kd", "integral_band", "u_limit", "kx",
                                                 "kx_dot", "shift_limit", "b_floor"}));
  ASSERT_EQ(entry.signals.size(), 2u);
  EXPECT_EQ(entry.signals[0].name, "integral");
  const ControllerContext context{paper_model(), 1e-3};
  const std::string prefix = "controller.pid.";
  EXPECT_EQ(entry.check(entry.params, context, prefix), "");
  ParamSet unstable = entry.params;
  unstable.get<PidParams>().ki = 300.0 * 65.0;
  const std::string message = entry.check(unstable, context, prefix);
  EXPECT_EQ(message.rfind("controller.pid.ki = 19500 must be in [0, ", 0), 0u) << message;
  ParamSet undamped = entry.params;
  undamped.get<PidParams>().kx = 0.1;
  EXPECT_NE(entry.check(undamped, context, prefix).find("controller.pid.kx_dot"), std::string::npos);
  const auto controller = entry.make(entry.params, context);
  EXPECT_EQ(controller->name(), "pid");
  EXPECT_EQ(controller->signals().size(), 2u);
}

}  // namespace
}  // namespace cartpole
