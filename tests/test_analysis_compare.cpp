// The compare figures and report on a compare folder built here from short
// runs (run_scenario + write_run) and a compare.json written by the test.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cartpole/analysis/compare_figures.h"
#include "cartpole/analysis/compare_report.h"
#include "cartpole/analysis/paper_claims.h"
#include "cartpole/app/run_scenario.h"
#include "cartpole/sim/atomic_file.h"
#include "cartpole/sim/errors.h"
#include "cartpole/sim/run_output.h"
#include "test_analysis_png.h"

namespace cartpole::analysis {
namespace {

namespace fs = std::filesystem;

const std::string kPaper = std::string(CARTPOLE_ASSET_DIR) + "/scenarios/paper.toml";

// Builds COMPARE_DIR with a run per (controller, plant) and compare.json;
// the second plant, when given, plays the engine in "divergence".
std::string build_compare_dir(const std::string& name, const std::vector<std::string>& controllers,
                              const std::vector<std::string>& plants) {
  const fs::path dir = fs::temp_directory_path() / ("cartpole_compare_" + name);
  fs::remove_all(dir);
  nlohmann::ordered_json doc;
  doc["scenario"] = "paper.toml";
  doc["seed"] = 0;
  doc["controllers"] = controllers;
  doc["plants"] = plants;
  doc["runs"] = nlohmann::ordered_json::array();
  doc["divergence"] = nlohmann::ordered_json::array();
  for (const std::string& c : controllers) {
    std::vector<RunOutcome> runs;
    for (const std::string& p : plants) {
      Scenario s = load_scenario(kPaper);
      apply_override(s, "sim.duration=1.5");
      s.controller = parse_controller_kind(c);
      s.sim.plant = parse_plant_kind(p);
      runs.push_back(run_scenario(s));
      write_run((dir / (c + "-" + p)).string(), runs.back().scenario, runs.back().result, runs.back().summary);
      doc["runs"].push_back({{"controller", c}, {"plant", p}, {"dir", c + "-" + p},
                             {"status", runs.back().summary["status"]}, {"metrics", runs.back().summary["metrics"]}});
    }
    if (runs.size() == 2) {
      double worst = 0.0;
      const Trajectory& a = runs[0].result.trajectory;
      const Trajectory& b = runs[1].result.trajectory;
      for (std::size_t k = 0; k < std::min(a.rows(), b.rows()); ++k) {
        worst = std::max(worst, std::abs(a.get(k, Column::kTheta) - b.get(k, Column::kTheta)));
      }
      doc["divergence"].push_back({{"controller", c}, {"reference_plant", plants[0]}, {"engine_plant", plants[1]},
                                   {"max_abs_theta_diff", worst}, {"max_abs_x_diff", nullptr},
                                   {"metric_deltas", {{"iae", 0.0}, {"settling_time", 0.0}}}});
    }
  }
  write_file_atomically((dir / "compare.json").string(), doc.dump(2));
  return dir.string();
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(CompareFigures, PaperFiguresPerPlantAndModelVsEngine) {
  const std::string dir = build_compare_dir("full", {"aftsmc-do", "afotvsmc"}, {"paper", "exact"});
  const CompareFiguresResult r = write_compare_figures(dir);
  const std::vector<std::string> expected = {
      "fig2_theta_paper", "fig2e_error_paper", "fig3_theta_dot_paper", "fig4_s_paper", "fig5_u_paper",
      "fig6_delta_paper", "fig2_theta_exact",  "fig6_delta_exact",     "model_vs_engine_aftsmc-do_paper_exact",
      "model_vs_engine_afotvsmc_paper_exact"};
  for (const std::string& name : expected) {
    EXPECT_TRUE(fs::exists(dir + "/figures/" + name + ".gp")) << name;
  }
  EXPECT_EQ(r.drawn.size(), 14u);  // 6 per plant + 2 pairs

  // The scripts read the runs' trajectory.csv at the header's column numbers.
  const std::string run = dir + "/aftsmc-do-paper/trajectory.csv";
  const std::string fig2 = read_file(dir + "/figures/fig2_theta_paper.gp");
  const std::string theta = "using " + std::to_string(csv_column(run, Column::kT)) + ":" +
                            std::to_string(csv_column(run, Column::kTheta));
  const std::string ref = "using 1:" + std::to_string(csv_column(run, Column::kThetaRef));
  EXPECT_TRUE(contains(fig2, "'../aftsmc-do-paper/trajectory.csv' " + theta)) << fig2;
  EXPECT_TRUE(contains(fig2, "'../afotvsmc-paper/trajectory.csv' " + theta)) << fig2;
  EXPECT_TRUE(contains(fig2, ref)) << fig2;
  const std::string fig6 = read_file(dir + "/figures/fig6_delta_paper.gp");
  EXPECT_TRUE(contains(fig6, "using 1:" + std::to_string(csv_column(run, Column::kDeltaHat)))) << fig6;
  EXPECT_TRUE(contains(fig6, "using 1:" + std::to_string(csv_column(run, Column::kDelta)))) << fig6;
  EXPECT_FALSE(contains(fig6, "afotvsmc-paper")) << "AFOTVSMC has no estimate to plot";
  const std::string fig4 = read_file(dir + "/figures/fig4_s_paper.gp");
  EXPECT_TRUE(contains(fig4, "using 1:" + std::to_string(csv_column(run, Column::kS))));
  const std::string fig5 = read_file(dir + "/figures/fig5_u_paper.gp");
  EXPECT_TRUE(contains(fig5, "using 1:" + std::to_string(csv_column(run, Column::kU))));
  EXPECT_TRUE(fs::exists(dir + "/figures/model_vs_engine_aftsmc-do_paper_exact.csv"));

  if (r.gnuplot_missing) GTEST_SKIP() << "gnuplot is not installed: scripts checked, PNGs not drawn";
  for (const DrawResult& d : r.drawn) {
    ASSERT_TRUE(d.rendered) << d.png;
    const testing::PngInfo png = testing::inspect_png(d.png);
    const bool pair = contains(d.png, "model_vs_engine");
    std::printf("%-55s %ux%u %7ju bytes ink %.3f colours %zu\n", fs::path(d.png).filename().c_str(), png.width,
                png.height, png.bytes, png.ink, png.colours);
    EXPECT_TRUE(png.valid) << d.png;
    EXPECT_EQ(png.width, 1000u);
    EXPECT_EQ(png.height, pair ? 800u : 600u);
    EXPECT_GT(png.bytes, 10000u) << d.png;
#ifdef CARTPOLE_HAVE_STB
    EXPECT_GT(png.ink, 0.01) << d.png;
    EXPECT_GT(png.colours, 4u) << d.png;
#endif
  }
}

TEST(CompareReport, SetUpMetricsFiguresDivergenceAndVerdicts) {
  const std::string dir = build_compare_dir("report", {"aftsmc-do", "afotvsmc"}, {"paper", "exact"});
  (void)write_compare_figures(dir);
  write_compare_report(dir);
  const std::string md = read_file(dir + "/report.md");
  std::printf("%s\n", md.substr(md.find("## The paper's claims")).c_str());
  EXPECT_TRUE(contains(md, "| sim.duration | 1.5 |"));
  EXPECT_TRUE(contains(md, "| sim.dt | 0.001 |"));
  EXPECT_TRUE(contains(md, "Gains of AFTSMC-DO (`[controller.aftsmc-do]`): alpha1 = 3"));
  EXPECT_TRUE(contains(md, "k1 = 5"));
  EXPECT_TRUE(contains(md, "| settling_time [s] |"));
  EXPECT_TRUE(contains(md, "| AFTSMC-DO | paper | exact |"));
  EXPECT_TRUE(contains(md, "### On the paper model (32)"));
  EXPECT_TRUE(contains(md, "### On the exact rigid-body model"));
  for (const char* claim : {"- faster convergence: **", "- lower steady-state error: **",
                            "- better tracking under disturbance: **", "- lower control effort: **",
                            "- accurate disturbance estimation: **"}) {
    std::size_t count = 0;
    for (std::size_t at = md.find(claim); at != std::string::npos; at = md.find(claim, at + 1)) {
      ++count;
      const std::string line = md.substr(at, md.find('\n', at) - at);
      EXPECT_TRUE(contains(line, "**reproduced**") || contains(line, "**not reproduced**")) << line;
      EXPECT_TRUE(contains(line, "AFTSMC-DO") || contains(line, "RMS(")) << line;
    }
    EXPECT_EQ(count, 2u) << claim;  // one per plant
  }
  if (fs::exists(dir + "/figures/fig2_theta_paper.png")) {
    EXPECT_TRUE(contains(md, "](figures/fig2_theta_paper.png)"));
    EXPECT_TRUE(contains(md, "](figures/model_vs_engine_aftsmc-do_paper_exact.png)"));
  } else {
    EXPECT_TRUE(contains(md, "run `gnuplot fig2_theta_paper.gp` in `figures/`"));
  }
}

TEST(CompareReport, WorksWithWhateverRunsArePresent) {
  const std::string dir = build_compare_dir("single", {"aftsmc-do"}, {"paper"});
  const CompareFiguresResult r = write_compare_figures(dir);
  EXPECT_EQ(r.drawn.size(), 6u);
  write_compare_report(dir);
  const std::string md = read_file(dir + "/report.md");
  EXPECT_TRUE(contains(md, "Not evaluated: no plant has both an AFTSMC-DO and an AFOTVSMC run."));
  EXPECT_TRUE(contains(md, "compare.json lists no model-vs-engine pairs."));
  // A run folder that went missing is skipped, not fatal.
  fs::remove_all(dir + "/aftsmc-do-paper");
  EXPECT_NO_THROW(write_compare_report(dir));
  EXPECT_THROW(write_compare_report(dir + "-nonexistent"), InputError);
}

TEST(PaperClaims, VerdictsFollowTheNumbers) {
  ClaimInput in;
  in.proposed = {{"settling_time", 1.0}, {"rms_e1_tail", 1e-5}, {"iae", 0.4}, {"u_energy", 100.0},
                 {"max_abs_u", 50.0}, {"delta_rms_error", 0.05}};
  in.proposed_status = "ok";
  in.baseline = {{"settling_time", nullptr}, {"rms_e1_tail", 1e-4}, {"iae", 0.5}, {"u_energy", 90.0},
                 {"max_abs_u", 60.0}};
  in.baseline_status = "ok";
  in.disturbance_rms = 0.5;
  in.estimation_floor = 0.2887;
  const std::vector<ClaimVerdict> v = evaluate_paper_claims(in);
  ASSERT_EQ(v.size(), 5u);
  for (const ClaimVerdict& c : v) std::printf("%s: %s (%s)\n", c.claim.c_str(), c.reproduced ? (*c.reproduced ? "reproduced" : "not reproduced") : "?", c.evidence.c_str());
  EXPECT_TRUE(*v[0].reproduced);   // 1 s vs never
  EXPECT_TRUE(*v[1].reproduced);
  EXPECT_TRUE(*v[2].reproduced);
  EXPECT_FALSE(*v[3].reproduced);  // more energy though a lower peak
  EXPECT_TRUE(*v[4].reproduced);   // 0.05 / 0.5 = 0.1 <= 0.2
  in.proposed_status = "diverged";
  for (const ClaimVerdict& c : evaluate_paper_claims(in)) EXPECT_FALSE(c.reproduced.value_or(true)) << c.claim;
}

}  // namespace
}  // namespace cartpole::analysis
