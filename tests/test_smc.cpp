// First-order sliding mode: the command by hand, the nominal closed loop
// s_dot = -K sat(s/phi) + Delta, the entry, and the paper's tracking case.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "analytic_closed_loop.h"
#include "cartpole/control/sliding_math.h"
#include "cartpole/control/smc.h"
#include "param_keys.h"

namespace cartpole {
namespace {

NominalModel paper_model() { return NominalModel(NominalKind::kPaper, CartPoleParams{}); }

// theta = 0.3, theta_dot = -0.2; paper nominal f = 9.273452067244,
// b = 3.056187945906 (see test_pid.cpp). lambda = 5, K = 20, phi = 0.1.
//   against (1.75, 0, -3): e = -1.45, e_dot = -0.2, s = -7.45, sat = -1:
//     u = (-9.273452 - 3 + 1 + 20) / 3.056188 = 2.855370182467
//   against (0.29, -0.22, -3): e = 0.01, e_dot = 0.02, s = 0.07, sat = 0.7:
//     u = (-9.273452 - 3 - 0.1 - 14) / 3.056188 = -8.629525583521
TEST(Smc, CommandMatchesTheHandComputedValue) {
  SmcController smc(SmcParams{5.0, 20.0, 0.1, 0.02}, paper_model());
  const Observation obs{0.0, 0.0, 0.0, 0.3, -0.2};
  std::vector<double> s(1);
  smc.reset(obs, {1.75, 0.0, -3.0});
  EXPECT_NEAR(smc.update(obs, {1.75, 0.0, -3.0}, 1e-3), 2.8553701824673268, 1e-10);
  smc.telemetry(s);
  EXPECT_NEAR(s[0], -7.45, 1e-12);
  EXPECT_NEAR(smc.update(obs, {0.29, -0.22, -3.0}, 1e-3), -8.629525583521257, 1e-10);
  smc.telemetry(s);
  EXPECT_NEAR(s[0], 0.07, 1e-12);
  EXPECT_EQ(smc.signals()[0].name, "s");
}

TEST(Smc, NominalClosedLoopIsTheReachingLaw) {
  // On x2_dot = f + b u + Delta: s_dot = x2_dot - x_d_ddot + lambda e_dot
  // must equal -K sat(s/phi) + Delta at any state where b is not regularized.
  const SmcParams p;
  const NominalModel model = paper_model();
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);  // test inputs only
  for (int i = 0; i < 1000; ++i) {
    const double theta = 1.3 * u(rng), theta_dot = 3.0 * u(rng), delta = u(rng);
    const ReferenceSample ref{1.0 + 0.5 * u(rng), u(rng), 3.0 * u(rng)};
    const double e = theta - ref.value, e_dot = theta_dot - ref.rate;
    const double command = smc_command(p, model.f(theta, theta_dot), model.b(theta), e, e_dot, ref.accel);
    const double x2_dot = model.f(theta, theta_dot) + model.b(theta) * command + delta;
    const double s = smc_surface(p, e, e_dot);
    ASSERT_NEAR(x2_dot - ref.accel + p.lambda * e_dot, -p.k * sat(s / p.phi) + delta, 1e-9) << i;
  }
}

TEST(Smc, TracksThePaperReferenceUnderThePaperDisturbance) {
  for (std::uint64_t seed : {0u, 1u, 2u}) {
    SmcController smc(SmcParams{}, paper_model());
    const test::LoopOutcome o = test::run_loop(test::paper_tracking_case(seed), smc);
    std::printf("smc seed %d: settling %.3f s (|e1| < 0.02), tail |e1| %.2e rad, max theta %.3f rad, max |u| %.1f N\n",
                static_cast<int>(seed), o.settling_time, o.max_abs_e1_tail, o.max_abs_theta, o.max_abs_u);
    ASSERT_TRUE(o.finite);
    EXPECT_LT(o.settling_time, 1.5);  // required < 3 s
    // Inside the layer |e| <= phi D / (K lambda); D ~ 3.5 rad/s^2 here.
    EXPECT_LT(o.max_abs_e1_tail, 5e-3);
    EXPECT_LT(o.max_abs_theta, std::numbers::pi / 2 - 0.1);
  }
}

TEST(Smc, EntryDescribesItsKeysAndChecksAcrossThem) {
  const ControllerEntry entry = smc_entry();
  EXPECT_EQ(entry.name, "smc");
  EXPECT_EQ(test::record_keys(entry.params).keys,
            (std::vector<std::string>{"lambda", "k", "phi", "b_floor"}));
  const ControllerContext context{paper_model(), 1e-3};
  const std::string prefix = "controller.smc.";
  EXPECT_EQ(entry.check(entry.params, context, prefix), "");
  ParamSet zero_layer = entry.params;
  zero_layer.get<SmcParams>().phi = 0.0;
  EXPECT_EQ(entry.check(zero_layer, context, prefix), "controller.smc.phi = 0 must be > 0");
  ParamSet thin_layer = entry.params;
  thin_layer.get<SmcParams>().phi = 0.01;  // K T / phi = 2
  const std::string message = entry.check(thin_layer, context, prefix);
  EXPECT_EQ(message.rfind("controller.smc.k * sim.control_period / controller.smc.phi = 2 must be <= 0.5", 0), 0u)
      << message;
  const auto controller = entry.make(entry.params, context);
  EXPECT_EQ(controller->name(), "smc");
  EXPECT_DOUBLE_EQ(controller->b_floor(), 0.02 * paper_model().b(0.0));
}

}  // namespace
}  // namespace cartpole
