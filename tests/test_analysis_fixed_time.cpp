// The fixed-time bounds against closed forms and a direct integration, and a
// small fixed-time study on the double integrator.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "cartpole/analysis/fixed_time_bound.h"
#include "cartpole/analysis/fixed_time_study.h"
#include "cartpole/base/atomic_file.h"
#include "cartpole/base/errors.h"
#include "fresh_dir.h"

namespace cartpole::analysis {
namespace {

namespace fs = std::filesystem;

const std::string kPaper = std::string(CARTPOLE_ASSET_DIR) + "/scenarios/paper.toml";

TEST(FixedTimeBound, PaperGains) {
  const AftsmcDoParams g;  // alpha1 3, alpha2 2, p/q 3/2, k1 5, k2 4, gamma1 0.8, gamma2 1.3
  const FixedTimeBound b = fixed_time_bound(g, 0.02);
  std::printf("reach standard %.6f s, reach sup %.6f s, band time %.6f s, total %.6f s (standard %.6f s)\n",
              b.reach_standard, b.reach_sup, b.band_time, b.total_sup, b.total_standard);
  // 1/(5 * 0.2) + 1/(4 * 0.3) = 1 + 0.8333.
  EXPECT_NEAR(b.reach_standard, 1.0 + 1.0 / 1.2, 1e-12);
  // int_0^inf ds / (5 s^0.8 + 4 s^1.3) = 1.4446663054658457 (SciPy quad).
  EXPECT_NEAR(b.reach_sup, 1.4446663054658457, 1e-6);
  EXPECT_LT(b.reach_sup, b.reach_standard);
  // r = 3/2: T_e = (2/alpha1) ln((alpha1 + alpha2 sqrt(eps)) / (alpha2 sqrt(eps))).
  const double w = std::sqrt(0.02);
  EXPECT_NEAR(b.band_time, (2.0 / 3.0) * std::log((3.0 + 2.0 * w) / (2.0 * w)), 1e-7);
  EXPECT_NEAR(band_entry_time(g, 1.0, 0.02), (2.0 / 3.0) * std::log((3.0 + 2.0 * w) / (2.0 * w) * 2.0 / 5.0), 1e-7);
  EXPECT_EQ(band_entry_time(g, 0.01, 0.02), 0.0);
  EXPECT_DOUBLE_EQ(b.total_sup, b.reach_sup + b.band_time);
  EXPECT_EQ(b.tail_rate, 3.0);
}

TEST(FixedTimeBound, ReachingTimeMatchesIntegratingTheReachingLaw) {
  const AftsmcDoParams g;
  // RK4 of s_dot = -k1 s^g1 - k2 s^g2 from s0 until s <= 1e-4, plus the rest
  // from 1e-4 (tiny) by the formula.
  for (double s0 : {0.5, 10.0, 1e4}) {
    double s = s0, t = 0.0;
    const double dt = 1e-5;
    const auto f = [&g](double x) { return x <= 0 ? 0.0 : -g.k1 * std::pow(x, g.gamma1) - g.k2 * std::pow(x, g.gamma2); };
    while (s > 1e-4) {
      const double a = f(s), b = f(s + 0.5 * dt * a), c = f(s + 0.5 * dt * b), d = f(s + dt * c);
      s += dt * (a + 2 * b + 2 * c + d) / 6;
      t += dt;
    }
    const double integrated = t + reaching_time(g, s);
    std::printf("s0 = %g: quadrature %.6f s, RK4 %.6f s\n", s0, reaching_time(g, s0), integrated);
    EXPECT_NEAR(reaching_time(g, s0), integrated, 2e-5);
    EXPECT_LT(reaching_time(g, s0), fixed_time_bound(g, 0.02).reach_sup);
  }
}

TEST(FixedTimeStudy, BoxesParseWithOneClearError) {
  const Box b = parse_box("0.5,2");
  EXPECT_EQ(b.theta, 0.5);
  EXPECT_EQ(b.theta_dot, 2.0);
  for (const char* bad : {"0.5", "0,1", "1,-1", "a,b", "1,inf"}) {
    try {
      (void)parse_box(bad);
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("expected THETA,THETA_DOT"), std::string::npos) << e.what();
    }
  }
}

TEST(FixedTimeStudy, DoubleIntegratorSettlesWithinTheBoundFromSmallAndHugeBoxes) {
  FixedTimeOptions o;
  o.scenario_path = kPaper;
  o.overrides = {"sim.duration=3", "nominal.model=double-integrator", "reference.kind=constant",
                 "reference.constant.value=0", "sim.max_abs_u=1e12"};
  o.plant = "double-integrator";
  o.boxes = {{0.5, 0.5}, {50, 50}};
  o.points = 2;  // the corners
  o.jobs = 2;
  ProgressLine quiet("test", 8, false);
  const FixedTimeStudy st = run_fixed_time_study(o, quiet);
  ASSERT_EQ(st.runs.size(), 8u);
  double worst_small = 0.0, worst_large = 0.0;
  for (const FixedTimeRun& r : st.runs) {
    std::printf("box %zu e1(0) %6g e2(0) %6g: %s, settling %.3f s, |s| %.3f s (ideal %.3f s)\n", r.box, r.e1_0,
                r.e2_0, r.status.c_str(), r.settling_time.value_or(-1), r.s_time.value_or(-1),
                r.ideal_s_time.value_or(-1));
    ASSERT_EQ(r.status, "ok");
    ASSERT_TRUE(r.settling_time.has_value());
    ASSERT_TRUE(r.s_time && r.ideal_s_time);
    EXPECT_LT(*r.settling_time, st.bound.total_sup);
    // The measured reaching time follows the ideal law within a few periods.
    EXPECT_NEAR(*r.s_time, *r.ideal_s_time, 0.06);
    (r.box == 0 ? worst_small : worst_large) = std::max(r.box == 0 ? worst_small : worst_large, *r.settling_time);
  }
  std::printf("worst settling: box 0.5 -> %.3f s, box 50 -> %.3f s, bound %.3f s\n", worst_small, worst_large,
              st.bound.total_sup);
  // A box 100 times larger costs well under 2 s more: fixed-time-like.
  EXPECT_LT(worst_large - worst_small, 2.0);

  const fs::path dir = ::cartpole::testing::fresh_dir("fixed_time");
  const bool drawn = write_fixed_time_outputs(dir.string(), st);
  for (const char* f : {"fixed_time.csv", "fixed_time.json", "fixed_time.md", "fixed_time.gp", "fixed_time_plot.csv"}) {
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  }
  EXPECT_EQ(drawn, fs::exists(dir / "fixed_time.png"));
  const std::string md = read_file((dir / "fixed_time.md").string());
  EXPECT_NE(md.find("within the bound"), std::string::npos);
  EXPECT_NE(md.find("does not reach 0 in finite time"), std::string::npos);
  const std::string csv = read_file((dir / "fixed_time.csv").string());
  EXPECT_EQ(csv.rfind("box,box_theta,box_theta_dot,controller,e1_0,e2_0,status,settling_time", 0), 0u);
}

}  // namespace
}  // namespace cartpole::analysis
