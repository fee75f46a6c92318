// The baseline controllers in closed loop on the Bullet ground truth:
// lqr balances the pole and recentres the cart on a finite track
// (assets/scenarios/upright.toml), the theta-only baselines track the paper's
// reference (assets/scenarios/paper.toml) and leave the track on upright.toml.
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cartpole/app/run_output.h"
#include "cartpole/app/builtin_registry.h"
#include "cartpole/app/run_scenario.h"
#include "cartpole/scenario/scenario.h"

namespace cartpole {
namespace {

TEST(BaselinesBullet, LqrHoldsTheUprightPoleOnTheTrackWithAHeavierPole) {
  Scenario s = load_builtin_scenario(CARTPOLE_ASSET_DIR "/scenarios/upright.toml");
  apply_override(s, "truth.pole_mass=0.13");  // 30% heavier than the nominal 0.1 kg
  s.select_plant("bullet");
  s.select_controller("lqr");
  const RunOutcome o = run_scenario(s);
  ASSERT_EQ(o.result.status, RolloutStatus::kOk) << o.result.reason;

  const auto& t = o.result.trajectory.column(Column::kT);
  const auto& x = o.result.trajectory.column(Column::kX);
  const auto& theta = o.result.trajectory.column(Column::kTheta);
  ASSERT_EQ(x.size(), theta.size());
  ASSERT_GT(t.back(), 9.9);

  double max_abs_x = 0.0;
  for (double v : x) max_abs_x = std::max(max_abs_x, std::abs(v));
  EXPECT_LT(max_abs_x, 0.5);

  // t_s: the first time after which |theta| < 1e-3 to the end of the run.
  std::size_t last_outside = 0;
  bool ever_outside = false;
  for (std::size_t i = 0; i < theta.size(); ++i) {
    if (!(std::abs(theta[i]) < 1e-3)) {
      last_outside = i;
      ever_outside = true;
    }
  }
  ASSERT_TRUE(ever_outside);  // it starts at 0.2 rad
  ASSERT_LT(last_outside + 1, theta.size()) << "|theta| never stays below 1e-3";
  const double t_s = t[last_outside + 1];
  std::printf("lqr upright, pole mass 0.13 kg: max |x| %.4f m, |theta| < 1e-3 from t_s = %.3f s, "
              "final theta %.2e rad, final x %.2e m\n",
              max_abs_x, t_s, theta.back(), x.back());
  EXPECT_LT(t_s, 6.0);
}

TEST(BaselinesBullet, ThetaOnlyBaselinesTrackThePaperReference) {
  for (const std::string name : {"pid", "smc", "super-twisting"}) {
    Scenario s = load_builtin_scenario(CARTPOLE_ASSET_DIR "/scenarios/paper.toml");
    s.select_plant("bullet");
    s.select_controller(name);
    const RunOutcome o = run_scenario(s);
    ASSERT_EQ(o.result.status, RolloutStatus::kOk) << name << ": " << o.result.reason;
    ASSERT_TRUE(o.metrics.settling_time.has_value()) << name << " never settles";
    EXPECT_LT(*o.metrics.settling_time, 3.0) << name;
    std::printf("%s on paper.toml, bullet: settling %.3f s, tail rms |e1| %.3e rad, tail max |e1| %.3e rad\n",
                name.c_str(), *o.metrics.settling_time, o.metrics.rms_e1_tail, o.metrics.max_abs_e1_tail);
  }
}

TEST(BaselinesBullet, ThetaOnlyPidLeavesTheTrackOnUpright) {
  Scenario s = load_builtin_scenario(CARTPOLE_ASSET_DIR "/scenarios/upright.toml");
  s.select_plant("bullet");
  s.select_controller("pid");
  const RunOutcome o = run_scenario(s);
  EXPECT_EQ(o.result.status, RolloutStatus::kTrackLimit) << o.result.reason;
  std::printf("pid upright: %s (%s)\n", std::string(to_string(o.result.status)).c_str(),
              o.result.reason.c_str());
}

TEST(BaselinesBullet, SmcLeavesTheTrackOnUprightAndHasNoSettlingTime) {
  // It caught the pole (|e1| in the band from 0.49 s) but left the track at
  // 2.25 s: a run that did not last its duration never settled.
  Scenario s = load_builtin_scenario(CARTPOLE_ASSET_DIR "/scenarios/upright.toml");
  s.select_controller("smc");
  const RunOutcome o = run_scenario(s);
  ASSERT_EQ(o.result.status, RolloutStatus::kTrackLimit) << o.result.reason;
  EXPECT_FALSE(o.result.metrics.settling_time.has_value());
  const nlohmann::ordered_json summary = summary_json(o);
  EXPECT_TRUE(summary.at("metrics").at("settling_time").is_null());
  EXPECT_FALSE(summary.at("settled").get<bool>());
}

}  // namespace
}  // namespace cartpole
