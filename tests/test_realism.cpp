// Truth-side realism the controller does not know about: each option acts,
// in the expected direction, on the exact plant.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cartpole/app/run_output.h"
#include "cartpole/app/builtin_registry.h"
#include "cartpole/app/run_scenario.h"
#include "cartpole/sim/sensor.h"
#include "cartpole/sim/trajectory.h"

namespace cartpole {
namespace {

Scenario exact_scenario() {
  Scenario s = default_scenario();
  s.select_plant("exact");
  s.sim.duration = 5.0;
  return s;
}

std::string csv_of(const RunOutcome& o) {
  std::string csv;
  write_trajectory_csv(o.result.trajectory, csv);
  return csv;
}

TEST(Realism, SaturationBoundsTheAppliedForce) {
  Scenario s = exact_scenario();
  const RunOutcome free_run = run_scenario(s);
  s.actuator.u_max = 25.0;
  const RunOutcome limited = run_scenario(s);
  ASSERT_EQ(limited.result.status, RolloutStatus::kOk) << limited.result.reason;
  double max_applied = 0.0, max_command = 0.0;
  for (std::size_t k = 0; k < limited.result.trajectory.rows(); ++k) {
    max_applied = std::max(max_applied, std::abs(limited.result.trajectory.get(k, Column::kU)));
    max_command = std::max(max_command, std::abs(limited.result.trajectory.get(k, Column::kUCommand)));
  }
  std::printf("u_max 25 N: max applied %.2f N, max commanded %.2f N; iae %.4f vs %.4f unlimited\n",
              max_applied, max_command, limited.metrics.iae, free_run.metrics.iae);
  EXPECT_LE(max_applied, 25.0);
  EXPECT_GT(max_command, 25.0);
  EXPECT_GT(limited.metrics.iae, free_run.metrics.iae);
}

TEST(Realism, DelayShiftsTheCommandAndDegradesTracking) {
  Scenario s = exact_scenario();
  const RunOutcome base = run_scenario(s);
  s.actuator.delay_periods = 5;
  const RunOutcome delayed = run_scenario(s);
  ASSERT_EQ(delayed.result.status, RolloutStatus::kOk);
  const Trajectory& tr = delayed.result.trajectory;
  for (std::size_t k = 0; k < 5; ++k) EXPECT_EQ(tr.get(k, Column::kU), 0.0);
  for (std::size_t k = 5; k < tr.rows(); k += 97) {
    EXPECT_EQ(tr.get(k, Column::kU), tr.get(k - 5, Column::kUCommand)) << k;
  }
  std::printf("delay 5 periods: iae %.4f vs %.4f, tail rms %.3e vs %.3e\n", delayed.metrics.iae,
              base.metrics.iae, delayed.metrics.rms_e1_tail, base.metrics.rms_e1_tail);
  EXPECT_GT(delayed.metrics.iae, base.metrics.iae);
  EXPECT_GT(delayed.metrics.rms_e1_tail, base.metrics.rms_e1_tail);
}

TEST(Realism, LagSmoothsTheForceAndALongLagDestabilises) {
  Scenario s = exact_scenario();
  const RunOutcome base = run_scenario(s);
  s.actuator.lag = 0.01;
  const RunOutcome lagged = run_scenario(s);
  ASSERT_EQ(lagged.result.status, RolloutStatus::kOk);
  // First period: u = u_cmd (1 - e^{-dt/tau}) after one substep from rest.
  const Trajectory& tr = lagged.result.trajectory;
  EXPECT_NEAR(tr.get(0, Column::kU), tr.get(0, Column::kUCommand) * (1.0 - std::exp(-0.1)), 1e-12);
  // A 10 ms lag low-passes the per-period compensation of rand(1): the applied
  // force varies far less. A 100 ms lag, 5x the observer's tau, destabilises.
  s.actuator.lag = 0.1;
  const RunOutcome slow = run_scenario(s);
  std::printf("lag 10 ms: u total variation %.0f N vs %.0f N without; lag 100 ms: %s at %.3f s\n",
              lagged.metrics.u_total_variation, base.metrics.u_total_variation,
              std::string(to_string(slow.result.status)).c_str(), slow.result.stopped_at.value_or(-1.0));
  EXPECT_LT(lagged.metrics.u_total_variation, 0.5 * base.metrics.u_total_variation);
  EXPECT_EQ(slow.result.status, RolloutStatus::kDiverged);
}

TEST(Realism, NoiseIsSeededReproducibleAndCostsAccuracy) {
  Scenario s = exact_scenario();
  const RunOutcome clean = run_scenario(s);
  s.sensor.theta_noise = 1e-3;
  s.sensor.theta_dot_noise = 1e-2;
  const RunOutcome a = run_scenario(s);
  const RunOutcome b = run_scenario(s);
  s.sensor.seed = 2;
  const RunOutcome c = run_scenario(s);
  EXPECT_EQ(csv_of(a), csv_of(b));
  EXPECT_NE(csv_of(a), csv_of(c));
  std::printf("noise: tail rms e1 %.3e vs %.3e clean\n", a.metrics.rms_e1_tail, clean.metrics.rms_e1_tail);
  EXPECT_GT(a.metrics.rms_e1_tail, 2.0 * clean.metrics.rms_e1_tail);
}

TEST(Realism, EncoderQuantisationLimitsTheSteadyStateError) {
  Scenario s = exact_scenario();
  const RunOutcome clean = run_scenario(s);
  s.sensor.theta_resolution = 2.0 * M_PI / 4096;  // a 12-bit encoder
  const RunOutcome q = run_scenario(s);
  ASSERT_EQ(q.result.status, RolloutStatus::kOk);
  std::printf("12-bit encoder: tail max |e1| %.3e rad (step %.3e), clean %.3e\n", q.metrics.max_abs_e1_tail,
              s.sensor.theta_resolution, clean.metrics.max_abs_e1_tail);
  EXPECT_GT(q.metrics.rms_e1_tail, clean.metrics.rms_e1_tail);
  EXPECT_LT(q.metrics.max_abs_e1_tail, 5.0 * s.sensor.theta_resolution);
}

// A step finer than a double can tell apart at the angle (5e-324, the least
// positive double: v / step overflows) quantises nothing: the run is the
// clean one, not a NaN blamed on the controller.
TEST(Realism, AnEncoderStepBelowTheAnglesPrecisionChangesNothing) {
  Scenario s = exact_scenario();
  const RunOutcome clean = run_scenario(s);
  s.sensor.theta_resolution = 5e-324;
  const RunOutcome fine = run_scenario(s);
  ASSERT_EQ(fine.result.status, RolloutStatus::kOk) << fine.result.reason;
  EXPECT_EQ(csv_of(fine), csv_of(clean));
  // Q(v) by hand: a 0.01 rad step rounds 0.123 to 0.12, and 1e-300 leaves 0.123 as it is.
  SensorParams p;
  p.theta_resolution = 0.01;
  EXPECT_DOUBLE_EQ(Sensor(p).measure(0.0, {0.0, 0.0, 0.123, 0.0}).theta, 0.12);
  p.theta_resolution = 1e-300;
  EXPECT_EQ(Sensor(p).measure(0.0, {0.0, 0.0, 0.123, 0.0}).theta, 0.123);
}

TEST(Realism, FrictionDampsAFreeSwing) {
  Scenario s = exact_scenario();
  s.select_controller("passive");
  s.disturbance.name = "zero";
  s.initial = {0.0, 0.0, 3.0, 0.0};  // near hanging: a pendulum swing
  const RunOutcome free_swing = run_scenario(s);
  s.truth.friction.pivot_viscous = 0.01;
  s.truth.friction.cart_viscous = 0.5;
  const RunOutcome damped = run_scenario(s);
  const auto swing = [](const RunOutcome& o) {  // late amplitude about pi
    double amplitude = 0.0;
    const Trajectory& tr = o.result.trajectory;
    for (std::size_t k = tr.rows() / 2; k < tr.rows(); ++k) {
      amplitude = std::max(amplitude, std::abs(std::remainder(tr.get(k, Column::kTheta) - M_PI, 2 * M_PI)));
    }
    return amplitude;
  };
  std::printf("late swing amplitude: %.4f rad free, %.4f rad with friction\n", swing(free_swing), swing(damped));
  EXPECT_NEAR(swing(free_swing), M_PI - 3.0, 1e-3);
  EXPECT_LT(swing(damped), 0.8 * swing(free_swing));
}

TEST(Realism, FiniteTrackStopsTheRunWithItsTime) {
  Scenario s = exact_scenario();
  s.track.half_length = 2.0;
  const RunOutcome o = run_scenario(s);
  ASSERT_EQ(o.result.status, RolloutStatus::kTrackLimit);
  ASSERT_TRUE(o.result.stopped_at.has_value());
  std::printf("track limit at t = %.3f s: %s\n", *o.result.stopped_at, o.result.reason.c_str());
  const nlohmann::ordered_json summary = summary_json(o);
  EXPECT_EQ(summary["status"], "track_limit");
  EXPECT_EQ(summary["track_limit_at"], *o.result.stopped_at);
  EXPECT_TRUE(summary["diverged_at"].is_null());
  for (double x : o.result.trajectory.column(Column::kX)) EXPECT_LE(std::abs(x), 2.0);
}

TEST(Realism, CartForceChannelMatchesDeltaOnThetaButMovesTheCart) {
  Scenario s = exact_scenario();
  s.select_controller("passive");
  s.disturbance.name = "constant";
  s.disturbance_params("constant").get<ConstantDisturbanceParams>().value = 0.5;
  s.sim.duration = 0.001;  // one step
  s.initial = {0.0, 0.0, 0.3, 0.0};
  const RunOutcome pole = run_scenario(s);
  s.disturbance_channel = DisturbanceChannel::kCartForce;
  const RunOutcome cart = run_scenario(s);
  const double dt = s.sim.dt;
  const auto theta_ddot = [dt](const RunOutcome& o) { return o.result.trajectory.get(1, Column::kThetaDot) / dt; };
  const auto x_ddot = [dt](const RunOutcome& o) { return o.result.trajectory.get(1, Column::kXDot) / dt; };
  EXPECT_NEAR(theta_ddot(pole), theta_ddot(cart), 1e-3);  // equal to O(dt)
  EXPECT_GT(std::abs(x_ddot(cart) - x_ddot(pole)), 0.1);
}

}  // namespace
}  // namespace cartpole
