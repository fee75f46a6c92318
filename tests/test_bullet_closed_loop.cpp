// Closed loop on the Bullet ground truth: the controllers keep the paper's
// nominal model (input gain 1.1x the truth), Bullet supplies the dynamics.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "cartpole/app/builtin_registry.h"
#include "cartpole/app/compare.h"
#include "cartpole/app/run_scenario.h"
#include "cartpole/app/validate.h"
#include "fresh_dir.h"

namespace cartpole {
namespace {

Scenario bullet_scenario(const std::string& controller) {
  Scenario s = default_scenario();
  s.select_plant("bullet");
  s.select_controller(controller);
  return s;
}

void expect_tracking_from_grid(double pole_mass_scale) {
  for (const std::string kind : {"aftsmc-do", "afotvsmc"}) {
    double worst_tail = 0.0, worst_settle = 0.0;
    for (double theta : {-1.2, -0.6, 0.0, 0.6, 1.2}) {
      for (double theta_dot : {-2.0, 0.0, 2.0}) {
        Scenario s = bullet_scenario(kind);
        s.initial.theta = theta;
        s.initial.theta_dot = theta_dot;
        s.truth.params.pole_mass = 0.1 * pole_mass_scale;
        const RunOutcome o = run_scenario(s);
        ASSERT_EQ(o.result.status, RolloutStatus::kOk)
            << kind << " from " << theta << ", " << theta_dot << ": " << o.result.reason;
        ASSERT_TRUE(o.metrics.settling_time.has_value()) << kind << " " << theta << " " << theta_dot;
        EXPECT_LT(o.metrics.max_abs_e1_tail, 1e-2) << kind << " " << theta << " " << theta_dot;
        worst_tail = std::max(worst_tail, o.metrics.max_abs_e1_tail);
        worst_settle = std::max(worst_settle, *o.metrics.settling_time);
      }
    }
    std::printf("%s on bullet, pole mass x%.1f, 15 initial conditions: worst settling %.3f s, worst tail |e1| %.3e\n",
                kind.c_str(), pole_mass_scale, worst_settle, worst_tail);
  }
}

TEST(BulletClosedLoop, BothControllersTrackFromAGridWithThePaperModel) { expect_tracking_from_grid(1.0); }

TEST(BulletClosedLoop, BothControllersTrackWithATwentyPercentHeavierPole) { expect_tracking_from_grid(1.2); }

TEST(BulletClosedLoop, TheObserverAbsorbsTheInputGainMismatch) {
  // On Bullet the observer faces the lumped uncertainty Delta + (b_true - b_paper) u:
  // it tracks that as well as it tracks Delta alone on the paper plant, and the
  // floor is the standard deviation of rand(1), 1/sqrt(12) = 0.289.
  Scenario s = bullet_scenario("aftsmc-do");
  const RunOutcome engine = run_scenario(s);
  s.select_plant("paper");
  const RunOutcome model = run_scenario(s);
  std::printf("lumped Delta RMS error: bullet %.4f, paper %.4f; vs injected Delta: bullet %.4f\n",
              *engine.metrics.lumped_delta_rms_error, *model.metrics.lumped_delta_rms_error,
              *engine.metrics.delta_rms_error);
  EXPECT_LT(*engine.metrics.lumped_delta_rms_error, 0.31);
  EXPECT_NEAR(*engine.metrics.lumped_delta_rms_error, *model.metrics.lumped_delta_rms_error, 0.01);
  EXPECT_GT(*engine.metrics.delta_rms_error, 1.0);  // the injected Delta alone is not what it sees
}

TEST(BulletClosedLoop, ExactPlantAndBulletAgreeInClosedLoop) {
  CompareSpec spec;
  spec.scenario_path = "defaults";
  spec.base = compile(default_scenario(), "defaults");
  spec.controllers = {CompareController("aftsmc-do"), CompareController("afotvsmc")};
  spec.plants = {"paper", "exact", "bullet"};
  spec.out_dir = ::cartpole::testing::fresh_dir("compare_three_plants");
  const CompareResult r = run_compare(spec);
  ASSERT_TRUE(r.all_ok);
  ASSERT_EQ(r.divergence.size(), 4u);  // per controller: paper and exact against bullet
  for (const RunDivergence& d : r.divergence) {
    ASSERT_TRUE(d.max_abs_theta_diff.has_value());
    std::printf("%s %s vs %s: max |dtheta| %.3e rad\n", d.controller.c_str(), d.reference_plant.c_str(),
                d.engine_plant.c_str(), *d.max_abs_theta_diff);
    EXPECT_EQ(d.engine_plant, "bullet");
    if (d.reference_plant == "exact") {
      EXPECT_LT(*d.max_abs_theta_diff, 1e-9);
      ASSERT_TRUE(d.max_abs_x_diff.has_value());
      EXPECT_LT(*d.max_abs_x_diff, 1e-6);
    } else {
      EXPECT_GT(*d.max_abs_theta_diff, 1e-4);  // paper's b is not the truth's
      EXPECT_FALSE(d.max_abs_x_diff.has_value());
    }
  }
  EXPECT_TRUE(std::filesystem::exists(spec.out_dir + "/compare.md"));
  EXPECT_TRUE(std::filesystem::exists(spec.out_dir + "/afotvsmc-bullet/trajectory.csv"));
}

TEST(BulletClosedLoop, ValidationPasses) {
  const ValidationReport report = validate_bullet(CartPoleParams{}, 1e-3, 10.0);
  std::printf("%s", report.table().c_str());
  EXPECT_TRUE(report.passed());
  EXPECT_GE(report.checks.size(), 20u);
}

}  // namespace
}  // namespace cartpole
