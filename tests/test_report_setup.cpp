// report.md's Set-up is the scenario's difference from the defaults, derived
// from the schema, plus the gains each controller ran with.
#include <gtest/gtest.h>

#include "cartpole/analysis/compare_report.h"
#include "cartpole/analysis/scenario_diff.h"
#include "cartpole/app/builtin_registry.h"
#include "cartpole/app/claims_output.h"
#include "cartpole/app/compare.h"
#include "fresh_dir.h"
#include "report_fixture.h"

namespace cartpole::analysis {
namespace {

using testing::build_report_dir;
using testing::has;

std::string setup_section(const std::string& md) {
  const auto begin = md.find("## Set-up");
  const auto end = md.find("## Metrics");
  return md.substr(begin, end - begin);
}

TEST(ScenarioDifference, DefaultsHaveNone) {
  EXPECT_TRUE(scenario_difference(default_scenario(), default_scenario()).empty());
}

TEST(ScenarioDifference, ListsChangedKeysOfEveryTable) {
  Scenario s = default_scenario();
  apply_override(s, "actuator.u_max=30");
  apply_override(s, "sensor.theta_noise=0.001");
  apply_override(s, "track.half_length=2");
  apply_override(s, "truth.pivot_viscous=0.01");
  std::vector<std::string> keys;
  for (const KeyDifference& d : scenario_difference(s, default_scenario())) keys.push_back(d.key);
  EXPECT_EQ(keys, (std::vector<std::string>{"truth.pivot_viscous", "actuator.u_max", "sensor.theta_noise",
                                            "track.half_length"}));
}

TEST(ScenarioDifference, LeavesOutComponentsNotSelectedAndTheControllers) {
  Scenario s = default_scenario();
  apply_override(s, "reference.kind=paper");
  apply_override(s, "reference.constant.value=0.4");  // constant is not selected: acts on nothing
  apply_override(s, "controller.aftsmc-do.k1=7");     // gains are printed on their own
  EXPECT_TRUE(scenario_difference(s, default_scenario()).empty());
  apply_override(s, "reference.kind=constant");
  const auto diff = scenario_difference(s, default_scenario());
  ASSERT_FALSE(diff.empty());
  bool value = false;
  for (const KeyDifference& d : diff) value = value || (d.key == "reference.constant.value" && d.value == "0.4");
  EXPECT_TRUE(value);
}

TEST(ReportSetup, ListsTheKeysTheRunChangedAndTheGains) {
  const std::string dir =
      build_report_dir("setup", {"aftsmc-do", "lqr"}, {"paper"},
                       {"sim.duration=1", "actuator.u_max=30", "sensor.theta_noise=0.001", "track.half_length=2.5"});
  const std::string setup = setup_section(compare_report_markdown(dir));
  EXPECT_TRUE(has(setup, "| actuator.u_max | 30"));
  EXPECT_TRUE(has(setup, "| sensor.theta_noise | 0.001"));
  EXPECT_TRUE(has(setup, "| track.half_length | 2.5"));
  EXPECT_TRUE(has(setup, "| sim.duration | 1"));
  EXPECT_FALSE(has(setup, "controller.name"));
  EXPECT_FALSE(has(setup, "truth.urdf")) << setup;  // resolved from the URDF on both sides
  EXPECT_FALSE(has(setup, "truth.cart_mass")) << setup;
  EXPECT_FALSE(has(setup, "reference.constant"));
  EXPECT_TRUE(has(setup, "Gains of AFTSMC-DO (`[controller.aftsmc-do]`): alpha1 = 3"));
  EXPECT_TRUE(has(setup, "Gains of LQR (`[controller.lqr]`)"));
}

TEST(ReportSetup, TheTitleNamesEveryControllerCompared) {
  const std::string dir = build_report_dir("title", {"aftsmc-do", "lqr", "smc"}, {"paper"}, {"sim.duration=0.5"});
  const std::string md = compare_report_markdown(dir);
  const std::string title = md.substr(0, md.find('\n'));
  EXPECT_EQ(title.rfind("# AFTSMC-DO, LQR and SMC: ", 0), 0u) << title;
  EXPECT_FALSE(has(title, "AFOTVSMC")) << title;
}

TEST(ReportSetup, TheEstimationVerdictUsesTheNoiseFloorOfThePaperDisturbance) {
  // The claims are judged by compare (compare.json "claims"), so the report
  // is of a real compare of the paper's scenario.
  Scenario scenario = load_builtin_scenario(testing::kPaperScenario);
  apply_override(scenario, "sim.duration=2");
  CompareSpec spec;
  spec.scenario_path = "paper.toml";
  spec.base = compile(scenario, "paper.toml");
  spec.controllers = {CompareController("aftsmc-do"), CompareController("afotvsmc")};
  spec.plants = {"paper"};
  spec.claims = default_claims(spec.base.scenario, {"aftsmc-do", "afotvsmc"});
  ASSERT_TRUE(spec.claims.has_value());
  spec.out_dir = ::cartpole::testing::fresh_dir("report_floor");
  (void)run_compare(spec);
  const std::string md = compare_report_markdown(spec.out_dir);
  EXPECT_TRUE(has(md, "sets a floor of 0.2887 rad/s^2")) << md;
  EXPECT_TRUE(has(md, "x floor, criterion <= 1.5 x floor")) << md;
}

}  // namespace
}  // namespace cartpole::analysis
