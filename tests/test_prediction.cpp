// k-step prediction and identification on recordings the project's own
// exact plant made with known parameters: prediction is exact to the
// integrator's precision, and identify recovers the parameters.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

#include "cartpole/analysis/identification.h"
#include "cartpole/analysis/prediction_report.h"
#include "cartpole/app/builtin_registry.h"
#include "cartpole/app/plants.h"
#include "cartpole/app/run_plan.h"
#include "cartpole/app/prediction.h"
#include "cartpole/app/run_scenario.h"
#include "cartpole/base/errors.h"
#include "cartpole/sim/replay_controller.h"
#include "cartpole/sim/trajectory.h"
#include "fresh_dir.h"

namespace cartpole {
namespace {

// The SensorsINI rig's published body and friction, a force gain 0.8 of
// the nominal, on the exact plant; the rig's 50 Hz loop.
RunPlan known_rig() {
  Scenario s = default_scenario();
  s.select_plant("exact");
  s.disturbance.name = "zero";
  s.truth.params = CartPoleParams{0.23, 0.087, 0.395, 9.81};
  s.truth.friction = Friction{6.34, 2.5e-4};
  s.truth.engine.cart_coulomb = 0.0;
  s.truth.engine.pivot_coulomb = 0.0;
  s.truth.engine.tip_mass = 0.0;
  s.sim.dt = 0.002;
  s.sim.control_period = 0.02;
  s.sim.duration = 3.0;
  s.initial = CartPoleState{0.0, 0.0, 2.8, 0.0};  // near hanging: a swing-up-like motion
  s.actuator.u_max = 6.21;
  s.actuator.gain = 0.8;
  return compile(s, "known rig");
}

// A command like a swing-up controller's: a square wave with a chirp, in N.
Recording command_only() {
  Recording r;
  for (int k = 0; k <= 150; ++k) {
    const double t = 0.02 * k;
    r.t.push_back(t);
    r.state.push_back({});
    r.command.push_back(6.21 * (std::sin(2.0 * 3.14159 * (0.8 + 0.5 * t) * t) > 0.0 ? 0.9 : -0.7));
    r.line.push_back(static_cast<std::size_t>(k + 2));
  }
  return r;
}

// The recording `scenario` makes of `command_only()`, through trajectory.csv's text.
Recording synthetic_recording(const RunPlan& plan) {
  std::unique_ptr<Plant> plant = make_plant(plan);
  ReplayController controller(command_only());
  const RolloutResult result = run_rollout(plan, *plant, controller);
  // Open loop the pole may fall: the recording only needs the whole duration.
  EXPECT_TRUE(lasted_its_duration(result.status)) << result.reason;
  std::string csv;
  write_trajectory_csv(result.trajectory, csv);
  return parse_recording(csv, "synthetic.csv", RecordingFormat{});
}

double largest(const std::vector<double>& v) {
  double m = 0.0;
  for (double e : v) {
    if (!std::isnan(e)) m = std::max(m, std::abs(e));
  }
  return m;
}

// What a fit costs: the prior's cost and Jacobian (1 + 2p predictions),
// then one prediction per trial and a Jacobian per step taken. Ceres' projected line search, its
// default on a bounded problem, took a Jacobian at every trial point too
// (and on Bullet's noisy differences shrank the steps to nothing).
void expect_one_jacobian_per_step(const analysis::IdentifyResult& r, std::size_t keys) {
  ASSERT_GE(r.iterations.size(), 2u);
  const std::size_t trials = r.iterations.size() - 1;
  EXPECT_LE(r.predictions, 1 + (1 + 2 * keys) * (1 + trials) + trials) << r.iterations.size() << " iterations";
}

TEST(Prediction, IsExactOnARecordingOfTheSamePlant) {
  const RunPlan rig = known_rig();
  const Recording rec = synthetic_recording(rig);
  ASSERT_EQ(rec.size(), 151u);
  const PredictionWindows w = make_windows(rec, {0.1, 0.2, 0.5}, 1);
  ASSERT_EQ(w.count(), 146u);  // rows 146..150 have no row 0.1 s later
  EXPECT_EQ(w.end[0], 5u);
  EXPECT_EQ(w.end[2], 25u);
  EXPECT_EQ(w.end[3 * 130 + 2], kNoRow);  // 0.5 s past row 130 is beyond the end
  Predictor predictor(rig);
  const PredictionErrors e = predictor.errors(rec, w);
  EXPECT_LT(largest(e.theta), 1e-9);
  EXPECT_LT(largest(e.x), 1e-9);

  // The published gain (1 instead of 0.8) is visibly wrong: the test can fail.
  Scenario wrong = rig.scenario;
  wrong.actuator.gain = 1.0;
  const PredictionErrors off = Predictor(compile(rig, wrong, "wrong gain")).errors(rec, w);
  EXPECT_GT(largest(off.x), 1e-3);
  EXPECT_GT(largest(off.theta), 1e-2);
}

TEST(Prediction, PoolsTheRootMeanSquarePerHorizon) {
  PredictionErrors a{{0.1, std::nan(""), 0.3, 0.5}, {0.01, std::nan(""), 0.02, 0.04}};
  const HorizonRmse r = pooled_rmse({&a}, 2);
  EXPECT_DOUBLE_EQ(r.theta[0], std::sqrt((0.01 + 0.09) / 2.0));
  EXPECT_DOUBLE_EQ(r.theta[1], 0.5);
  EXPECT_EQ(r.windows[0], 2u);
  EXPECT_EQ(r.windows[1], 1u);
  EXPECT_DOUBLE_EQ(r.x[1], 0.04);
}

TEST(Prediction, TheGapBetweenTwoModelsIsTheirPredictionsDifference) {
  // Two models' errors (predicted minus recorded) on one recording, two
  // windows of one horizon; the second window has no row for the horizon.
  analysis::PredictionStudy study;
  study.horizons = {0.1};
  study.windows.resize(1);
  study.windows[0].horizons = 1;
  study.windows[0].start = {0, 1};
  study.models.resize(2);
  study.models[0].model = "exact";
  study.models[1].model = "bullet";
  study.models[0].errors = {PredictionErrors{{0.1, std::nan("")}, {0.004, std::nan("")}}};
  study.models[1].errors = {PredictionErrors{{-0.2, std::nan("")}, {0.001, std::nan("")}}};
  // Across the wrap: 3.1 and -3.1 rad errors are 0.083 rad apart, not 6.2.
  study.models[0].errors[0].theta[0] = 3.1;
  study.models[1].errors[0].theta[0] = -3.1;
  const std::vector<analysis::ModelGap> gaps = analysis::model_gaps(study);
  ASSERT_EQ(gaps.size(), 1u);
  EXPECT_EQ(gaps[0].a, "exact");
  EXPECT_EQ(gaps[0].b, "bullet");
  EXPECT_EQ(gaps[0].rmse.windows[0], 1u);
  EXPECT_NEAR(gaps[0].rmse.theta[0], 2.0 * std::numbers::pi - 6.2, 1e-12);
  EXPECT_NEAR(gaps[0].rmse.x[0], 0.003, 1e-15);
}

TEST(Identify, RecoversKnownGainAndFrictionsWithinOnePercent) {
  const RunPlan truth = known_rig();
  const std::vector<Recording> recs{synthetic_recording(truth)};
  Scenario prior = truth.scenario;
  prior.actuator.gain = 1.0;
  prior.truth.friction = Friction{5.0, 4e-4};
  analysis::IdentifySpec spec{compile(truth, prior, "prior"), {"actuator.gain", "truth.cart_viscous", "truth.pivot_viscous"}, {0.1, 0.2, 0.5},
                              5, 2, 50, false};
  const analysis::IdentifyResult r = analysis::identify(spec, recs);
  ASSERT_EQ(r.keys.size(), 3u);
  EXPECT_NEAR(r.keys[0].fitted, 0.8, 0.008);
  EXPECT_NEAR(r.keys[1].fitted, 6.34, 0.0634);
  EXPECT_NEAR(r.keys[2].fitted, 2.5e-4, 2.5e-6);
  EXPECT_EQ(r.rank, 3);
  EXPECT_DOUBLE_EQ(r.fitted.actuator.gain, r.keys[0].fitted);
  EXPECT_LT(r.final_cost, 1e-6 * r.initial_cost);
  expect_one_jacobian_per_step(r, 3);
}

TEST(Identify, ReportsThatAGainAndTheMassesCannotBeSeparated) {
  // Scaling the gain, both masses and both frictions by one factor changes no trajectory.
  const RunPlan truth = known_rig();
  const std::vector<Recording> recs{synthetic_recording(truth)};
  Scenario prior = truth.scenario;
  prior.actuator.gain = 0.9;
  analysis::IdentifySpec spec{compile(truth, prior, "prior"),
                              {"actuator.gain", "truth.cart_mass", "truth.pole_mass", "truth.cart_viscous",
                               "truth.pivot_viscous"},
                              {0.2},
                              10,
                              2,
                              10,
                              false};
  const analysis::IdentifyResult r = analysis::identify(spec, recs);
  EXPECT_EQ(r.rank, 4);
  const std::vector<std::string> notes = analysis::identifiability_notes(r);
  ASSERT_FALSE(notes.empty());
  EXPECT_NE(notes[0].find("rank 4 of 5"), std::string::npos) << notes[0];
  EXPECT_NE(notes[0].find("actuator.gain"), std::string::npos) << notes[0];
}

TEST(Identify, ConvergesOnBulletWithTheCartHittingItsEndStops) {
  // Bullet's prediction is not smooth in a key at the differences' 1e-4
  // steps once the cart meets a bumper (an impact falls on a whole step),
  // so its finite-difference gradient is noisy; the fit converges anyway.
  Scenario s = known_rig().scenario;
  s.select_plant("bullet");
  s.track.half_length = 0.22;
  s.track.end_stop = EndStop::kBumper;
  s.track.restitution = 0.3;
  const RunPlan truth = compile(s, "known rig on Bullet");
  const std::vector<Recording> recs{synthetic_recording(truth)};
  double reach = 0.0;
  for (const CartPoleState& x : recs[0].state) reach = std::max(reach, std::abs(x.x));
  ASSERT_GT(reach, 0.2195);  // the recording does run into a stop
  Scenario prior = truth.scenario;
  prior.actuator.gain = 1.0;
  prior.truth.friction = Friction{5.0, 4e-4};
  const analysis::IdentifyResult r = analysis::identify(
      {compile(truth, prior, "prior"), {"actuator.gain", "truth.cart_viscous", "truth.pivot_viscous"}, {0.1, 0.2, 0.5},
       5, 2, 50, false},
      recs);
  EXPECT_NEAR(r.keys[0].fitted, 0.8, 0.008);
  EXPECT_NEAR(r.keys[1].fitted, 6.34, 0.0634);
  EXPECT_NEAR(r.keys[2].fitted, 2.5e-4, 2.5e-6);
  expect_one_jacobian_per_step(r, 3);
}

TEST(Identify, EvaluatesItsVariantsWithoutReadingTheUrdfAgain) {
  // The truth names a URDF that is gone once the plan is compiled: every
  // evaluation of the fit, and the models of a prediction study, are
  // variants of the compiled plan and must not read it again.
  namespace fs = std::filesystem;
  const std::string dir = testing::fresh_dir("identify_urdf_once");
  fs::create_directories(dir);
  const std::string urdf = dir + "/rig.urdf";
  fs::copy_file(CARTPOLE_ASSET_DIR "/rig-sensorsini.urdf", urdf);
  Scenario named = known_rig().scenario;
  named.truth.urdf = urdf;
  const RunPlan truth = compile(named, "known rig");
  const std::vector<Recording> recs{synthetic_recording(truth)};
  Scenario prior = truth.scenario;
  prior.actuator.gain = 1.0;
  const RunPlan prior_plan = compile(truth, prior, "prior");
  fs::remove_all(dir);
  ASSERT_THROW((void)compile(prior, "prior"), InputError);  // the file is gone indeed

  const analysis::IdentifyResult r =
      analysis::identify({prior_plan, {"actuator.gain"}, {0.1, 0.2}, 10, 2, 20, false}, recs);
  EXPECT_NEAR(r.keys[0].fitted, 0.8, 0.008);
  analysis::ProgressLine quiet("test", 1, false);
  const analysis::PredictionStudy study =
      analysis::run_prediction_study({prior_plan, {"nominal", "exact"}, {0.1}, 10, 2}, recs, quiet);
  EXPECT_EQ(study.models.size(), 2u);
  EXPECT_GT(study.models[0].pooled.x[0], study.models[1].pooled.x[0]);  // the frictionless model is worse
}

}  // namespace
}  // namespace cartpole
