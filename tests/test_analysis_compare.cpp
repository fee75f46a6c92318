// The compare figures and report on a compare folder built here from short
// runs (run_scenario + write_run) and a compare.json written by the test.
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cartpole/app/compare.h"

#include "cartpole/app/claims_output.h"
#include <nlohmann/json.hpp>

#include "cartpole/app/builtin_registry.h"
#include "cartpole/app/compare.h"
#include "cartpole/analysis/compare_figures.h"
#include "cartpole/analysis/compare_report.h"
#include "cartpole/analysis/compare_set.h"
#include "cartpole/app/json_text.h"
#include "cartpole/app/run_scenario.h"
#include "cartpole/base/atomic_file.h"
#include "cartpole/base/errors.h"
#include "cartpole/app/run_output.h"
#include "test_analysis_png.h"
#include "fresh_dir.h"

namespace cartpole::analysis {
namespace {

namespace fs = std::filesystem;

const std::string kPaper = std::string(CARTPOLE_ASSET_DIR) + "/scenarios/paper.toml";

// Builds COMPARE_DIR with a run per (controller, plant) and compare.json;
// the second plant, when given, plays the engine in "divergence".
std::string build_compare_dir(const std::string& name, const std::vector<std::string>& controllers,
                              const std::vector<std::string>& plants,
                              const std::vector<std::string>& overrides = {"sim.duration=1.5"}) {
  const fs::path dir = ::cartpole::testing::fresh_dir("compare_" + name);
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
      Scenario s = load_builtin_scenario(kPaper);
      for (const std::string& o : overrides) apply_override(s, o);
      s.select_controller(c);
      s.select_plant(p);
      runs.push_back(run_scenario(s));
      write_run((dir / (c + "-" + p)).string(), runs.back());
      doc["runs"].push_back({{"controller", c}, {"plant", p}, {"dir", c + "-" + p},
                             {"status", to_string(runs.back().result.status)}, {"metrics", metrics_json(runs.back())}});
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
      "model_vs_engine_afotvsmc_paper_exact", "fig_x_exact", "fig_x_dot_exact"};
  for (const std::string& name : expected) {
    EXPECT_TRUE(fs::exists(dir + "/figures/" + name + ".gp")) << name;
  }
  EXPECT_EQ(r.drawn.size(), 16u);  // 6 per plant + the cart's x, x_dot on exact + 2 pairs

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
  EXPECT_TRUE(contains(fig6, "using 1:" + std::to_string(csv_column(run, "delta_hat")))) << fig6;
  EXPECT_TRUE(contains(fig6, "using 1:" + std::to_string(csv_column(run, Column::kDelta)))) << fig6;
  EXPECT_FALSE(contains(fig6, "afotvsmc-paper")) << "AFOTVSMC has no estimate to plot";
  const std::string fig4 = read_file(dir + "/figures/fig4_s_paper.gp");
  EXPECT_TRUE(contains(fig4, "using 1:" + std::to_string(csv_column(run, "s"))));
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
  EXPECT_TRUE(contains(md, "| sim.duration | 1.5 |"));
  EXPECT_FALSE(contains(md, "| sim.dt |"));  // the default: not part of the difference
  EXPECT_TRUE(contains(md, "Gains of AFTSMC-DO (`[controller.aftsmc-do]`): alpha1 = 3"));
  EXPECT_TRUE(contains(md, "k1 = 5"));
  EXPECT_TRUE(contains(md, "| settling_time [s] |"));
  EXPECT_TRUE(contains(md, "| AFTSMC-DO | paper | exact |"));
  // compare.json judged no claims: no claims section.
  EXPECT_FALSE(contains(md, "claims")) << md;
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
  EXPECT_FALSE(contains(md, "Not evaluated"));
  EXPECT_FALSE(contains(md, "## The paper's claims"));
  EXPECT_TRUE(contains(md, "compare.json lists no model-vs-engine pairs."));
  // A run folder that went missing is skipped, not fatal.
  fs::remove_all(dir + "/aftsmc-do-paper");
  EXPECT_NO_THROW(write_compare_report(dir));
  EXPECT_THROW(write_compare_report(dir + "-nonexistent"), InputError);
}

std::vector<std::string> figure_names(const CompareFiguresResult& r) {
  std::vector<std::string> names;
  for (const DrawResult& d : r.drawn) names.push_back(fs::path(d.script).stem().string());
  return names;
}

// The passive controller has no sliding surface (s is NaN throughout) and no
// estimate: Fig. 4 and Fig. 6 are left out instead of an empty plot that
// gnuplot refuses, and the report is written.
TEST(CompareFigures, PassiveControllerLeavesOutTheFiguresItHasNoDataFor) {
  const std::string dir = build_compare_dir("passive", {"passive"}, {"paper"}, {"sim.duration=1"});
  const CompareFiguresResult r = write_compare_figures(dir);
  EXPECT_EQ(figure_names(r), (std::vector<std::string>{"fig2_theta_paper", "fig2e_error_paper",
                                                       "fig3_theta_dot_paper", "fig5_u_paper"}));
  EXPECT_EQ(r.failed, std::vector<std::string>{});
  EXPECT_FALSE(fs::exists(dir + "/figures/fig4_s_paper.gp"));
  for (const DrawResult& d : r.drawn) EXPECT_FALSE(contains(read_file(d.script), "NaN notitle")) << d.script;
  ASSERT_NO_THROW(write_compare_report(dir));
  const std::string md = read_file(dir + "/report.md");
  EXPECT_TRUE(contains(md, "Fig. 2, pole angle"));
  EXPECT_FALSE(contains(md, "Fig. 4"));
  if (!r.gnuplot_missing) {
    for (const DrawResult& d : r.drawn) EXPECT_TRUE(d.rendered) << d.png;
  }
}

// Runs that stop at once: one with a single row (|u| over sim.max_abs_u at
// t = 0) and one whose trajectory.csv has no rows, with null metrics. The
// figures that have data are drawn, the others left out, and report.md
// says "not decidable" where both runs failed.
TEST(CompareReport, RunsWithZeroOrOneRowAndNullMetrics) {
  const std::string dir =
      build_compare_dir("stopped", {"aftsmc-do", "afotvsmc"}, {"paper"}, {"sim.duration=1", "sim.max_abs_u=1e-9"});
  const std::string csv = dir + "/afotvsmc-paper/trajectory.csv";
  const std::string text = read_file(csv);
  write_file_atomically(csv, text.substr(0, text.find('\n') + 1));  // the header alone
  auto doc = parse_ordered_json(read_file(dir + "/compare.json"));
  for (auto& [key, value] : doc["runs"][1]["metrics"].items()) value = nullptr;
  write_file_atomically(dir + "/compare.json", doc.dump(2));

  CompareFiguresResult r;
  ASSERT_NO_THROW(r = write_compare_figures(dir));
  EXPECT_EQ(r.failed, std::vector<std::string>{});
  for (const std::string& name : figure_names(r)) {
    EXPECT_FALSE(contains(read_file(dir + "/figures/" + name + ".gp"), "afotvsmc-paper")) << name;
  }
  ASSERT_NO_THROW(write_compare_report(dir));
  const std::string md = read_file(dir + "/report.md");
  EXPECT_TRUE(contains(md, "| status | diverged | diverged |")) << md;
  EXPECT_TRUE(contains(md, "| rms_e1_tail [rad] | — | — |")) << md;
  // Claims on stopped runs are judged by compare (Claims.AStoppedOrFallenRunNeverPasses); this folder has none.
  EXPECT_FALSE(contains(md, "## The paper's claims")) << md;
}

// A figure gnuplot fails on is a warning and a line in `failed`; the other
// figures and the report are still written.
TEST(CompareFigures, AGnuplotFailureIsAWarningNotAnError) {
  const std::string dir = build_compare_dir("gnuplot_fails", {"aftsmc-do"}, {"paper"}, {"sim.duration=0.5"});
  const fs::path bin = fs::path(dir) / "fake-bin";
  fs::create_directories(bin);
  // Fails on Fig. 4 only, like gnuplot on an empty plot; draws the others.
  write_file_atomically((bin / "gnuplot").string(),
                        "#!/bin/sh\n"
                        "for a; do script=$a; done\n"
                        "case $script in fig4_s_*) echo \"line 20: all points y value undefined!\" >&2; exit 1;; esac\n"
                        // Each twin it is asked for (-e outfile='...', svgfile=, pdffile=).
                        "for a; do case $a in *file=*) printf '\\211PNG' > \"$(echo \"$a\" | sed \"s/^[a-z]*file='//; s/'$//\")\";; esac; done\n");
  fs::permissions(bin / "gnuplot", fs::perms::owner_all);
  fs::create_directories(dir + "/figures");
  write_file_atomically(dir + "/figures/fig4_s_paper.png", "stale PNG of an earlier compare");
  const char* old_path = std::getenv("PATH");
  const std::string saved = old_path != nullptr ? old_path : "";
  setenv("PATH", (bin.string() + ":" + saved).c_str(), 1);
  CompareFiguresResult r;
  EXPECT_NO_THROW(r = write_compare_figures(dir));
  setenv("PATH", saved.c_str(), 1);
  ASSERT_EQ(r.failed.size(), 1u);
  std::printf("%s\n", r.failed[0].c_str());
  EXPECT_TRUE(contains(r.failed[0], "fig4_s_paper.gp (exit 1): line 20: all points y value undefined!")) << r.failed[0];
  EXPECT_EQ(r.drawn.size(), 6u);
  std::size_t rendered = 0;
  for (const DrawResult& d : r.drawn) rendered += d.rendered;
  EXPECT_EQ(rendered, 5u);
  EXPECT_FALSE(fs::exists(dir + "/figures/fig4_s_paper.png"));  // no stale PNG
  ASSERT_NO_THROW(write_compare_report(dir));
  const std::string md = read_file(dir + "/report.md");
  EXPECT_TRUE(contains(md, "not drawn; run `gnuplot fig4_s_paper.gp` in `figures/`")) << md;
  EXPECT_TRUE(contains(md, "](figures/fig2_theta_paper.png)")) << md;
}

// The gnuplot scripts of a set's figures, in order.
std::vector<std::string> figure_scripts(const CompareSet& set) {
  std::vector<std::string> scripts;
  for (const CompareFigure& f : plan_compare_figures(set).figures) scripts.push_back(gnuplot_script(f.figure));
  return scripts;
}

// compare hands its runs on in memory: the set built from them gives the
// report and the figures of the folder read back, and needs none of the
// JSON and TOML files the runs wrote (only their rows, from trajectory.csv).
TEST(CompareSet, TheRunsInMemoryGiveWhatTheFolderReadBackGives) {
  CompareSpec spec;
  spec.scenario_path = kPaper;
  Scenario scenario = load_builtin_scenario(kPaper);
  apply_override(scenario, "sim.duration=1");
  spec.base = compile(scenario, kPaper);
  spec.controllers = {CompareController("aftsmc-do"), CompareController("afotvsmc")};
  spec.plants = {"paper", "exact"};
  spec.claims = default_claims(spec.base.scenario, {"aftsmc-do", "afotvsmc"});
  spec.out_dir = ::cartpole::testing::fresh_dir("compare_in_memory");
  const CompareResult result = run_compare(spec);
  ASSERT_EQ(result.runs.size(), 4u);
  const CompareSet read_back = read_compare_set(spec.out_dir);
  const std::string report = compare_report_markdown(read_back);
  const std::vector<std::string> scripts = figure_scripts(read_back);
  ASSERT_EQ(read_back.pairs.size(), 2u);
  ASSERT_TRUE(read_back.pairs[0].divergence.has_value());
  EXPECT_TRUE(contains(report, "| AFTSMC-DO | paper | exact |")) << report;
  EXPECT_TRUE(contains(report, "Gains of AFTSMC-DO")) << report;
  EXPECT_TRUE(contains(report, "- faster convergence: **")) << report;

  for (const RunOutcome& run : result.runs) {
    const std::string dir = spec.out_dir + "/" + run.scenario.controller.name + "-" + run.scenario.plant.name;
    fs::remove(dir + "/summary.json");
    fs::remove(dir + "/scenario.toml");
  }
  fs::remove(spec.out_dir + "/compare.json");
  const CompareSet in_memory = compare_set(spec, result);
  EXPECT_EQ(in_memory.controllers, read_back.controllers);
  EXPECT_EQ(in_memory.plants, read_back.plants);
  ASSERT_EQ(in_memory.runs.size(), read_back.runs.size());
  for (std::size_t i = 0; i < in_memory.runs.size(); ++i) {
    for (const MetricInfo& m : metric_table()) {
      EXPECT_EQ(in_memory.runs[i].metrics[m.id], read_back.runs[i].metrics[m.id]) << m.key;
    }
  }
  EXPECT_EQ(compare_report_markdown(in_memory), report);
  EXPECT_EQ(figure_scripts(in_memory), scripts);
  // The folder without its JSON and TOML files has nothing to read back.
  EXPECT_THROW((void)read_compare_set(spec.out_dir), InputError);
}

// compare judges the paper's claims by default for the paper's scenario,
// writes them under their names in compare.json, and the report shows each
// claim on each plant with its verdict and margin.
TEST(CompareReport, ThePaperScenarioGivesThePapersFiveClaimsWithMargins) {
  Scenario scenario = load_builtin_scenario(kPaper);
  apply_override(scenario, "sim.duration=1.5");
  CompareSpec spec;
  spec.scenario_path = "paper.toml";
  spec.base = compile(scenario, "paper.toml");
  spec.controllers = {CompareController("aftsmc-do"), CompareController("afotvsmc")};
  spec.plants = {"paper", "exact"};
  spec.claims = default_claims(spec.base.scenario, {"aftsmc-do", "afotvsmc"});
  ASSERT_TRUE(spec.claims.has_value());
  spec.out_dir = ::cartpole::testing::fresh_dir("compare_paper_claims");
  const CompareResult result = run_compare(spec);
  ASSERT_EQ(result.claims.size(), 10u);  // five claims on two plants
  const auto doc = nlohmann::ordered_json::parse(read_file(spec.out_dir + "/compare.json"));
  ASSERT_TRUE(doc.contains("claims"));
  EXPECT_EQ(doc["claims"]["verdicts"]["faster convergence"].size(), 2u);
  write_compare_report(spec.out_dir);
  const std::string md = read_file(spec.out_dir + "/report.md");
  EXPECT_TRUE(contains(md, "## The paper's claims"));
  EXPECT_TRUE(contains(md, "### On the paper model (32)"));
  EXPECT_TRUE(contains(md, "### On the exact rigid-body model"));
  for (const char* claim : {"- faster convergence: **", "- lower steady-state error: **",
                            "- better tracking under disturbance: **", "- lower control effort: **",
                            "- accurate disturbance estimation: **"}) {
    std::size_t count = 0;
    for (std::size_t at = md.find(claim); at != std::string::npos; at = md.find(claim, at + 1)) {
      ++count;
      const std::string line = md.substr(at, md.find('\n', at) - at);
      EXPECT_TRUE(contains(line, "**reproduced**") || contains(line, "**not reproduced**") || contains(line, "**tie**")) << line;
      EXPECT_TRUE(contains(line, ", margin ")) << line;
      EXPECT_TRUE(contains(line, "AFTSMC-DO") || contains(line, "RMS(")) << line;
    }
    EXPECT_EQ(count, 2u) << claim;  // one per plant
  }
  // Another scenario, or the paper's without both controllers, judges none by default.
  EXPECT_FALSE(default_claims(spec.base.scenario, {"aftsmc-do", "lqr"}).has_value());
}

}  // namespace
}  // namespace cartpole::analysis
