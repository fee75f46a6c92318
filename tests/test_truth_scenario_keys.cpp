// The engine-truth keys of the scenario (flexible pole, end stops, pole
// contact): their ranges, with one line naming the key and the bound, and
// what the loop and the summary make of them.
#include <filesystem>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cartpole/app/run_output.h"
#include "cartpole/app/builtin_registry.h"
#include "cartpole/app/bullet_module.h"
#include "cartpole/app/plants.h"
#include "cartpole/app/run_plan.h"
#include "cartpole/app/run_scenario.h"
#include "cartpole/base/errors.h"

namespace cartpole {
namespace {

Scenario with(std::initializer_list<const char*> overrides) {
  Scenario s = default_scenario();
  s.sim.duration = 1.0;
  for (const char* o : overrides) apply_override(s, o);
  return s;
}

std::string run_error(const Scenario& s) {
  try {
    (void)run_scenario(s);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(TruthScenarioKeys, AResolvedTruthIsNotParsedAgain) {
  // Every run of a sweep or a compare is a variant of one compiled plan:
  // its truth keeps the plan's values and the URDF is not read again.
  const std::string urdf = ::testing::TempDir() + "/resolved_once.urdf";
  std::filesystem::copy_file(std::string(CARTPOLE_ASSET_DIR) + "/cartpole-tipmass.urdf", urdf,
                             std::filesystem::copy_options::overwrite_existing);
  Scenario s = with({});
  s.truth.urdf = urdf;
  const RunPlan base = compile(s, "s");
  const double tip_mass = base.scenario.truth.engine.tip_mass;
  EXPECT_GT(tip_mass, 0.0);
  std::filesystem::remove(urdf);
  Scenario copy = base.scenario;
  copy.sim.duration = 0.5;
  RunPlan variant;
  EXPECT_NO_THROW(variant = compile(base, copy, "copy"));
  EXPECT_EQ(variant.scenario.truth.engine.tip_mass, tip_mass);
  EXPECT_EQ(run_plan(variant).result.status, RolloutStatus::kOk);
  // Compiled afresh, the scenario's file is read again (and here, missing, refused).
  EXPECT_THROW((void)compile(copy, "copy"), InputError);
  // So is another file a variant names.
  copy.truth.urdf = urdf + ".other";
  EXPECT_THROW((void)compile(base, copy, "copy"), InputError);
}

TEST(TruthScenarioKeys, ABrokenRuleReadsTheSameFromTheScenarioAndFromThePlant) {
  // truth.cart_static below truth.cart_coulomb: one rule, one message,
  // whether a scenario or a hand-built plant breaks it.
  const std::string message = "truth.cart_static = 1.0 N must be 0 or >= truth.cart_coulomb = 2.0 N";
  Scenario s = with({"truth.cart_coulomb=2", "truth.cart_static=1"});
  EXPECT_EQ(run_error(s), message);
  EngineTruth engine;
  engine.cart_coulomb = 2.0;
  engine.cart_static = 1.0;
  try {
    (void)make_bullet_plant(CartPoleParams{}, Friction{}, BulletIntegrator::kRk4, engine);
    ADD_FAILURE() << "built a plant with stiction below its dry friction";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), message);
  }
}

// One message with the true range, from --set and from a file alike.
TEST(TruthScenarioKeys, ZeroSegmentsAreRefusedWithTheTrueRange) {
  Scenario s = default_scenario();
  try {
    apply_override(s, "truth.pole_segments=0");
    ADD_FAILURE() << "truth.pole_segments=0 was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "--set truth.pole_segments=0: must be an integer in [1, 32]");
  }
  try {
    (void)parse_scenario("[truth]\npole_segments = 0\n", "zero.toml", builtin_registry());
    ADD_FAILURE() << "pole_segments = 0 was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "zero.toml: truth.pole_segments must be an integer in [1, 32], got 0");
  }
}

TEST(TruthScenarioKeys, AFlexiblePoleNeedsABendingFrequency) {
  EXPECT_EQ(run_error(with({"truth.pole_segments=2"})),
            "truth.pole_bending_hz = 0.0 must be > 0 when truth.pole_segments = 2 > 1");
}

TEST(TruthScenarioKeys, ABendingFrequencyTheStepCannotResolveIsRefusedWithTheBound) {
  const std::string error = run_error(with({"truth.pole_segments=3", "truth.pole_bending_hz=80"}));
  EXPECT_NE(error.find("truth.pole_bending_hz = 80.0 Hz is above 23.92 Hz, the most that sim.dt = 0.001 s"),
            std::string::npos)
      << error;
  // A finer step resolves it.
  EXPECT_EQ(run_error(with({"truth.pole_segments=3", "truth.pole_bending_hz=80", "sim.dt=1e-4",
                            "sim.control_period=1e-3"})),
            "");
}

TEST(TruthScenarioKeys, OutOfRangeValuesAreRefusedAtTheOverride) {
  const auto refused = [](const char* assignment, const std::string& expected) {
    Scenario s = default_scenario();
    try {
      apply_override(s, assignment);
      ADD_FAILURE() << assignment << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  };
  refused("track.restitution=1.5", "--set track.restitution=1.5: must be a finite number in [0, 1]");
  refused("track.restitution=-0.1", "in [0, 1]");
  refused("constraints.x_max=-1", "--set constraints.x_max=-1: must be");
  refused("constraints.du_max=nan", "--set constraints.du_max=nan: must be");
  refused("truth.pole_damping_ratio=2", "in [0, 1]");
  refused("truth.pivot_height=0", "truth.pivot_height=0");
  refused("truth.pole_bending_hz=-1", "truth.pole_bending_hz=-1");
  refused("truth.pole_segments=33", "--set truth.pole_segments=33: must be an integer in [1, 32]");
  refused("track.end_stop=wall", "track.end_stop=wall");
}

TEST(TruthScenarioKeys, WithBumpersTheRunGoesOnAndTheSummaryCountsTheImpacts) {
  // Open loop, the cart pushed by 20 sin(2t) N along a 0.2 m track.
  const Scenario base = with({"controller.name=open-loop", "controller.open-loop.amplitude=20", "track.half_length=0.2",
                              "initial.theta=3.141592653589793"});
  const RunOutcome stopped_run = run_scenario(base);
  const nlohmann::ordered_json stopped = summary_json(stopped_run);
  EXPECT_EQ(stopped_run.result.status, RolloutStatus::kTrackLimit);
  EXPECT_FALSE(stopped.contains("end_stops"));

  Scenario bumper = base;
  apply_override(bumper, "track.end_stop=bumper");
  apply_override(bumper, "track.restitution=0.5");
  const RunOutcome bounced_run = run_scenario(bumper);
  // It lasts its duration (the pole, left hanging, counts as fallen).
  EXPECT_TRUE(lasted_its_duration(bounced_run.result.status)) << bounced_run.result.reason;
  const nlohmann::ordered_json bounced = summary_json(bounced_run);
  EXPECT_GE(bounced.at("end_stops").at("impacts").get<int>(), 1);
  EXPECT_GT(bounced.at("end_stops").at("max_impact_speed").get<double>(), 0.5);
  // The metrics say the same, and the cart went to the stops: no track left.
  const auto& metrics = bounced.at("metrics");
  EXPECT_EQ(metrics.at("end_stop_impacts"), bounced.at("end_stops").at("impacts"));
  EXPECT_EQ(metrics.at("max_impact_speed"), bounced.at("end_stops").at("max_impact_speed"));
  EXPECT_LT(metrics.at("track_margin").get<double>(), 1e-3);
  EXPECT_GT(metrics.at("max_abs_x").get<double>(), 0.2 - 1e-3);
  // No bound set: nothing reported.
  EXPECT_TRUE(bounced.at("constraints").empty());
  // A bound on x inside the stops: the run reports the periods past it and by how far.
  Scenario bounded = bumper;
  apply_override(bounded, "constraints.x_max=0.15");
  const nlohmann::ordered_json touched = summary_json(run_scenario(bounded));
  const auto& x_bound = touched.at("constraints").at("x_max");
  EXPECT_EQ(x_bound.at("bound").get<double>(), 0.15);
  EXPECT_GT(x_bound.at("violating_periods").get<int>(), 0);
  // One period per violating sample, but the last sample, which has none (it rests on the stop).
  EXPECT_NEAR(x_bound.at("time_in_violation").get<double>(),
              (x_bound.at("violating_periods").get<double>() - 1.0) * bounded.sim.control_period, 1e-9);
  // The cart reached the stop at 0.2 m (within the bumper's millimetre), 0.05 m past the bound.
  EXPECT_NEAR(x_bound.at("largest_violation").get<double>(), touched.at("metrics").at("max_abs_x").get<double>() - 0.15, 1e-12);
  EXPECT_NEAR(x_bound.at("largest_violation").get<double>(), 0.05, 2e-3);
  EXPECT_EQ(touched.at("constraints").size(), 1u);
  // A track without stops has no impacts to count.
  EXPECT_TRUE(stopped.at("metrics").at("end_stop_impacts").is_null());

  // The analytic plants have no stops: the run ends at the limit as before.
  Scenario exact = bumper;
  apply_override(exact, "sim.plant=exact");
  EXPECT_EQ(run_scenario(exact).result.status, RolloutStatus::kTrackLimit);
}

TEST(TruthScenarioKeys, AControllerReadsTheConstraintsFromItsContext) {
  const Scenario s = with({"constraints.u_max=3", "constraints.x_max=0.4"});
  const ControllerContext context = controller_context(s);
  EXPECT_EQ(context.constraints[Bound::kU], 3.0);
  EXPECT_EQ(context.constraints[Bound::kX], 0.4);
  EXPECT_EQ(context.constraints[Bound::kDu], 0.0);  // not set
}

TEST(TruthScenarioKeys, EveryControllerRunsOnAFlexibleContactingPole) {
  for (const ControllerEntry& entry : builtin_registry()->controllers.entries()) {
    Scenario s = with({"truth.pole_segments=2", "truth.pole_bending_hz=12", "truth.pole_contact=true",
                       "track.half_length=2", "track.end_stop=bumper", "reference.kind=constant"});
    s.select_controller(entry.name);
    const RunOutcome run = run_scenario(s);
    EXPECT_NE(run.result.status, RolloutStatus::kDiverged) << entry.name << ": " << run.result.reason;
  }
}

}  // namespace
}  // namespace cartpole
