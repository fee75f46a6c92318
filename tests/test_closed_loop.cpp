// Closed-loop outcomes on the analytic plants, with the numbers they judged.
#include <nlohmann/json.hpp>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <span>
#include <string>

#include <gtest/gtest.h>

#include "cartpole/app/builtin_registry.h"
#include "cartpole/app/run_scenario.h"
#include "cartpole/plant/analytic_plants.h"
#include "cartpole/control/aftsmc_do.h"
#include "cartpole/scenario/scenario.h"
#include "cartpole/sim/metrics.h"
#include "cartpole/sim/rollout.h"
#include "cartpole/app/run_output.h"

namespace cartpole {
namespace {

Scenario paper_scenario(const std::string& controller) {
  Scenario s = default_scenario();  // the defaults are Section IV of the paper
  s.select_controller(controller);
  s.truth.params = CartPoleParams{};
  return s;
}

RolloutResult run_on_paper_plant(const Scenario& s) {
  PaperPlant plant(s.truth.params);
  const RunPlan plan = compile(s, "paper scenario");
  auto controller = make_controller(plan);
  return run_rollout(plan, plant, *controller);
}

TEST(ClosedLoop, BothControllersTrackFromAGridOfInitialConditions) {
  for (const std::string kind : {"aftsmc-do", "afotvsmc"}) {
    double worst_settle = 0.0, worst_tail = 0.0;
    for (double theta : {-1.2, -0.6, 0.0, 0.6, 1.2}) {
      for (double theta_dot : {-2.0, -1.0, 0.0, 1.0, 2.0}) {
        Scenario s = paper_scenario(kind);
        s.initial.theta = theta;
        s.initial.theta_dot = theta_dot;
        const RolloutResult r = run_on_paper_plant(s);
        ASSERT_EQ(r.status, RolloutStatus::kOk) << kind << " from " << theta << ", "
                                                << theta_dot << ": " << r.reason;
        const Metrics m = compute_metrics(r.trajectory, s.sim.duration, s.metrics.settle_band);
        ASSERT_TRUE(m.settling_time.has_value()) << kind << " " << theta << " " << theta_dot;
        worst_settle = std::max(worst_settle, *m.settling_time);
        worst_tail = std::max(worst_tail, m.max_abs_e1_tail);
        if (kind == "aftsmc-do") {
          EXPECT_LT(*m.settling_time, 2.0) << theta << ", " << theta_dot;
          EXPECT_LT(m.max_abs_e1_tail, 1e-3) << theta << ", " << theta_dot;
        } else {
          EXPECT_LT(m.max_abs_e1_tail, 1e-2) << theta << ", " << theta_dot;
        }
      }
    }
    std::printf("%s on the paper plant, 25 initial conditions: worst settling %.3f s, worst tail |e1| %.3e rad\n",
                kind.c_str(), worst_settle, worst_tail);
  }
}

TEST(ClosedLoop, AftsmcDoDoesNotChatterSampleToSample) {
  // With a smooth disturbance, a sigma estimate that lagged the command by one
  // period would alternate u from sample to sample (gain rho_hat / delta > 1).
  // Measure the period-2 content: sum (u_k - 2u_{k-1} + u_{k-2})^2 over
  // sum (u_k - u_{k-1})^2 is 4 for a pure alternation and ~0 for a smooth u.
  Scenario s = paper_scenario("aftsmc-do");
  s.disturbance_params("paper").get<PaperDisturbanceParams>().rand_scale = 0.0;
  const RolloutResult r = run_on_paper_plant(s);
  ASSERT_EQ(r.status, RolloutStatus::kOk);
  const auto& u = r.trajectory.column(Column::kU);
  const std::span<const double> sigma = r.trajectory.column_named("sigma").value();
  double second = 0.0, first = 0.0, max_step = 0.0, max_sigma = 0.0;
  for (std::size_t k = 2000; k < u.size(); ++k) {  // t >= 2 s
    second += std::pow(u[k] - 2 * u[k - 1] + u[k - 2], 2);
    first += std::pow(u[k] - u[k - 1], 2);
    max_step = std::max(max_step, std::abs(u[k] - u[k - 1]));
    max_sigma = std::max(max_sigma, std::abs(sigma[k]));
  }
  std::printf("t >= 2 s: period-2 ratio %.3e, max |u_k - u_k-1| %.3e N, max |sigma| %.3e\n",
              second / first, max_step, max_sigma);
  EXPECT_LT(second / first, 0.05);
  EXPECT_LT(max_step, 0.05);
}

TEST(ClosedLoop, PrintedLawCostsFarMoreControlEffort) {
  // The printed (21)-(22) doubles x_d_ddot and the alpha terms instead of
  // cancelling them. It still converges here (near s = 0 the gamma1 < 1 term
  // has unbounded gain), but it fights its own feed-forward: measure the cost.
  Scenario corrected = paper_scenario("aftsmc-do");
  Scenario printed = corrected;
  printed.controller_params("aftsmc-do").get<AftsmcDoParams>().law = AftsmcLaw::kPrinted;
  const RolloutResult rc = run_on_paper_plant(corrected);
  const RolloutResult rp = run_on_paper_plant(printed);
  ASSERT_EQ(rc.status, RolloutStatus::kOk);
  const Metrics mc = compute_metrics(rc.trajectory, 10.0, 0.02);
  const Metrics mp = compute_metrics(rp.trajectory, 10.0, 0.02);
  std::printf("max |u|: corrected %.1f N, printed %.1f N; u energy: %.0f vs %.0f N^2 s\n", mc.max_abs_u,
              mp.max_abs_u, mc.u_energy, mp.u_energy);
  EXPECT_GT(mp.max_abs_u, 10.0 * mc.max_abs_u);
  EXPECT_GT(mp.u_energy, 5.0 * mc.u_energy);
}

TEST(ClosedLoop, SameSeedSameBytesOtherSeedOtherBytes) {
  const auto csv_of = [](std::uint64_t seed, const std::string& plant) {
    Scenario s = paper_scenario("aftsmc-do");
    s.disturbance_seed = seed;
    s.select_plant(plant);
    std::unique_ptr<Plant> p;
    if (plant == "paper") p = std::make_unique<PaperPlant>(s.truth.params);
    else p = std::make_unique<ExactPlant>(s.truth.params, s.truth.friction);
    const RunPlan plan = compile(s, "paper scenario");
    auto controller = make_controller(plan);
    const RolloutResult r = run_rollout(plan, *p, *controller);
    std::string csv;
    write_trajectory_csv(r.trajectory, csv);
    const Metrics m = compute_metrics(r.trajectory, s.sim.duration, s.metrics.settle_band);
    const RunOutcome outcome{plan.scenario, plan.toml, r, m, s.controller.name, s.selected_controller_params(), {}};
    return csv + summary_json(outcome).dump();
  };
  for (const std::string plant : {"paper", "exact"}) {
    EXPECT_EQ(csv_of(5, plant), csv_of(5, plant));
    EXPECT_NE(csv_of(5, plant), csv_of(6, plant));
  }
}

TEST(ClosedLoop, DivergenceIsReportedWithTimeAndReason) {
  Scenario s = paper_scenario("aftsmc-do");
  s.sim.max_abs_u = 30.0;  // the transient needs ~47 N
  const RolloutResult r = run_on_paper_plant(s);
  ASSERT_EQ(r.status, RolloutStatus::kDiverged);
  ASSERT_TRUE(r.stopped_at.has_value());
  EXPECT_NE(r.reason.find("exceeds sim.max_abs_u = 30 N"), std::string::npos) << r.reason;
  // The last row is the failing sample: its state and command, no applied
  // force (NaN, an empty CSV field); no row past it; every applied u within the bound.
  const Trajectory& tr = r.trajectory;
  const std::size_t last = tr.rows() - 1;
  EXPECT_EQ(tr.get(last, Column::kT), *r.stopped_at);
  EXPECT_TRUE(std::isnan(tr.get(last, Column::kU)));
  EXPECT_GT(std::abs(tr.get(last, Column::kUCommand)), 30.0);
  for (std::size_t k = 0; k < last; ++k) EXPECT_LE(std::abs(tr.get(k, Column::kU)), 30.0);
  const Metrics m = compute_metrics(tr, s.sim.duration, s.metrics.settle_band);
  EXPECT_TRUE(std::isfinite(m.u_energy));
  EXPECT_TRUE(std::isnan(m.rms_e1_tail));  // stopped before the tail: no tail metrics
  EXPECT_EQ(m.horizon, *r.stopped_at);
}

TEST(ClosedLoop, APoleLostOnAnUprightTaskIsFellNotOk) {
  // No force from 0.3 rad: the pole falls past pi/2 and stays down; the run
  // lasts its duration. On the upright tasks that is "fell".
  Scenario s = paper_scenario("passive");
  s.sim.duration = 3.0;
  for (const Task task : {Task::kBalance, Task::kTrack}) {
    s.task = task;
    const RolloutResult r = run_on_paper_plant(s);
    ASSERT_EQ(r.status, RolloutStatus::kFell);
    EXPECT_EQ(to_string(r.status), "fell");
    ASSERT_TRUE(r.metrics.time_to_fall.has_value());
    EXPECT_FALSE(r.stopped_at.has_value());  // it lasted its duration: its metrics cover the horizon
    EXPECT_DOUBLE_EQ(r.metrics.horizon, 3.0);
    EXPECT_GE(r.metrics.max_abs_e1_tail, std::numbers::pi / 2);
    EXPECT_NE(r.reason.find("not held"), std::string::npos) << r.reason;
    EXPECT_NE(r.reason.find("at t >= 1.5 s"), std::string::npos) << r.reason;
    const RunOutcome record{s, {}, r, r.metrics, s.controller.name, s.selected_controller_params(), {}};
    EXPECT_EQ(summary_json(record)["status"], "fell");
  }
  // A swing-up starts hanging: it fell when it does not end upright.
  s.task = Task::kSwingUp;
  s.initial.theta = 3.0;
  s.initial.theta_dot = 0.0;
  const RolloutResult hanging = run_on_paper_plant(s);
  EXPECT_EQ(hanging.status, RolloutStatus::kFell);
  EXPECT_NE(hanging.reason.find("did not end upright"), std::string::npos) << hanging.reason;
  // The paper's controller on its own task keeps the pole: ok.
  EXPECT_EQ(run_on_paper_plant(paper_scenario("aftsmc-do")).status, RolloutStatus::kOk);
}

TEST(ClosedLoop, RegularisationIsRecordedWhenThePoleCrossesHorizontal) {
  // From below horizontal (1.7 rad) swinging up at 3 rad/s to a constant 1 rad:
  // the pole passes |theta| = pi/2, where b(x) = 0, with momentum.
  for (const std::string kind : {"aftsmc-do", "afotvsmc"}) {
    Scenario s = paper_scenario(kind);
    s.reference.name = "constant";
    s.reference_params("constant").get<ConstantReferenceParams>().value = 1.0;
    s.initial.theta = 1.7;
    s.initial.theta_dot = -3.0;
    const RolloutResult r = run_on_paper_plant(s);
    ASSERT_EQ(r.status, RolloutStatus::kOk) << r.reason;
    ASSERT_TRUE(r.regularization.first_active_at.has_value());
    std::printf("%s: regularised for %zu samples from %.3f s to %.3f s\n", kind.c_str(),
                r.regularization.active_samples, *r.regularization.first_active_at,
                *r.regularization.last_active_at);
    EXPECT_GT(r.regularization.active_samples, 5u);
    EXPECT_LT(*r.regularization.last_active_at, 0.2);
    EXPECT_EQ(r.first_half_pi_crossing, 0.0);  // it starts beyond pi/2
    std::size_t flagged = 0;
    for (double f : r.trajectory.column(Column::kBRegularized)) flagged += f == 1.0;
    EXPECT_EQ(flagged, r.regularization.active_samples);
    const Metrics m = compute_metrics(r.trajectory, s.sim.duration, s.metrics.settle_band);
    EXPECT_LT(m.max_abs_e1_tail, 1e-2);
  }
}

}  // namespace
}  // namespace cartpole
