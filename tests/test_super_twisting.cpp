// Super-twisting: the command and the w update by hand, the nominal closed
// loop, the entry, and the paper's tracking case.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "analytic_closed_loop.h"
#include "cartpole/control/sliding_math.h"
#include "cartpole/control/super_twisting.h"
#include "param_keys.h"

namespace cartpole {
namespace {

NominalModel paper_model() { return NominalModel(NominalKind::kPaper, CartPoleParams{}); }

// theta = 0.3, theta_dot = -0.2 against (1.75, 0, -3); paper nominal
// f = 9.273452067244, b = 3.056187945906. lambda = 5, k1 = 7.5, k2 = 27.5:
//   s = -7.45, v = 7.5 sqrt(7.45) + w
//   w = 0:      u = (-9.273452 - 3 + 1 + 20.471077) / 3.056188 = 3.009489007707
//   w = k2 T = 0.0275 one period later (sign(s) = -1):      u = 3.018487145415
TEST(SuperTwisting, CommandAndIntegratorMatchTheHandComputedValues) {
  SuperTwistingController st(SuperTwistingParams{5.0, 7.5, 27.5, 0.02}, paper_model());
  const Observation obs{0.0, 0.0, 0.0, 0.3, -0.2};
  const ReferenceSample ref{1.75, 0.0, -3.0};
  std::vector<double> values(2);
  st.reset(obs, ref);
  EXPECT_NEAR(st.update(obs, ref, 1e-3), 3.00948900770687, 1e-10);
  st.telemetry(values);
  EXPECT_NEAR(values[0], -7.45, 1e-12);
  EXPECT_EQ(values[1], 0.0);
  EXPECT_NEAR(st.update(obs, ref, 1e-3), 3.018487145415266, 1e-10);
  st.telemetry(values);
  EXPECT_NEAR(values[1], 0.0275, 1e-15);
  st.reset(obs, ref);  // reset clears w
  EXPECT_NEAR(st.update(obs, ref, 1e-3), 3.00948900770687, 1e-10);
}

TEST(SuperTwisting, NominalClosedLoopIsTheSuperTwistingAlgorithm) {
  // On x2_dot = f + b u + Delta: s_dot = -k1 |s|^1/2 sign(s) + w + Delta.
  const SuperTwistingParams p;
  const NominalModel model = paper_model();
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);  // test inputs only
  for (int i = 0; i < 1000; ++i) {
    const double theta = 1.3 * u(rng), theta_dot = 3.0 * u(rng), delta = u(rng), w = 2.0 * u(rng);
    const ReferenceSample ref{1.0 + 0.5 * u(rng), u(rng), 3.0 * u(rng)};
    const double e = theta - ref.value, e_dot = theta_dot - ref.rate;
    const double command =
        super_twisting_command(p, model.f(theta, theta_dot), model.b(theta), e, e_dot, ref.accel, w);
    const double x2_dot = model.f(theta, theta_dot) + model.b(theta) * command + delta;
    const double s = e_dot + p.lambda * e;
    ASSERT_NEAR(x2_dot - ref.accel + p.lambda * e_dot, -p.k1 * sig_pow(s, 0.5) + w + delta, 1e-9) << i;
  }
}

TEST(SuperTwisting, TracksThePaperReferenceUnderThePaperDisturbance) {
  for (std::uint64_t seed : {0u, 1u, 2u}) {
    SuperTwistingController st(SuperTwistingParams{}, paper_model());
    const test::LoopOutcome o = test::run_loop(test::paper_tracking_case(seed), st);
    std::printf("super-twisting seed %d: settling %.3f s (|e1| < 0.02), tail |e1| %.2e rad, max theta %.3f rad, max |u| %.1f N\n",
                static_cast<int>(seed), o.settling_time, o.max_abs_e1_tail, o.max_abs_theta, o.max_abs_u);
    ASSERT_TRUE(o.finite);
    EXPECT_LT(o.settling_time, 1.5);  // required < 3 s
    EXPECT_LT(o.max_abs_e1_tail, 1e-3);
    EXPECT_LT(o.max_abs_theta, std::numbers::pi / 2 - 0.1);
  }
}

TEST(SuperTwisting, EntryDescribesItsKeysAndChecks) {
  const ControllerEntry entry = super_twisting_entry();
  EXPECT_EQ(entry.name, "super-twisting");
  EXPECT_EQ(test::record_keys(entry.params).keys,
            (std::vector<std::string>{"lambda", "k1", "k2", "b_floor"}));
  const ControllerContext context{paper_model(), 1e-3};
  const std::string prefix = "controller.super-twisting.";
  EXPECT_EQ(entry.check(entry.params, context, prefix), "");
  ParamSet no_integral = entry.params;
  no_integral.get<SuperTwistingParams>().k2 = 0.0;
  EXPECT_EQ(entry.check(no_integral, context, prefix), "controller.super-twisting.k2 = 0 must be > 0");
  const auto controller = entry.make(entry.params, context);
  EXPECT_EQ(controller->name(), "super-twisting");
  ASSERT_EQ(controller->signals().size(), 2u);
  EXPECT_EQ(controller->signals()[0].name, "s");
}

}  // namespace
}  // namespace cartpole
