// A 1-D sweep plots each chosen metric against its parameter: median, the
// p5-p95 band, per controller, with stopped and unsettled rows marked.
#include <algorithm>
#include <filesystem>

#include <gtest/gtest.h>

#include "cartpole/base/atomic_file.h"
#include "cli_runner.h"
#include "test_analysis_png.h"

namespace cartpole::analysis {
namespace {

namespace fs = std::filesystem;
using cartpole::testing::fresh_dir;
using cartpole::testing::run_cli;

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(ReportSweepPlots, OneAxisGivesAMetricAgainstTheParameter) {
  const std::string out = fresh_dir("line_plots");
  const auto r = run_cli({"sweep", cartpole::testing::kPaperScenario, "--controllers", "aftsmc-do,passive", "--plant",
                          "paper", "--set", "sim.duration=2.5", "--grid", "initial.theta=0.1:0.4:3", "--random",
                          "truth.pole_mass=uniform(0.09,0.11)", "--samples", "3", "--metric", "settling_time,iae",
                          "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* metric : {"settling_time", "iae"}) {
    const std::string gp = out + "/plots/line_" + std::string(metric) + ".gp";
    ASSERT_TRUE(fs::exists(gp)) << gp;
    const std::string script = read_file(gp);
    EXPECT_TRUE(has(script, "AFTSMC-DO median")) << script;
    EXPECT_TRUE(has(script, "AFTSMC-DO p5-p95")) << script;
    EXPECT_TRUE(has(script, "PASSIVE median")) << script;
  }
  // passive never settles: its 9 rows are marked.
  const std::string settling = read_file(out + "/plots/line_settling_time.gp");
  EXPECT_TRUE(has(settling, "PASSIVE never settled (9)")) << settling;
  const std::string csv = read_file(out + "/plots/line_settling_time_aftsmc-do.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "initial.theta,median,p5,p95,n");
  EXPECT_EQ(cartpole::testing::line_count(csv), 4);
  const std::string png = out + "/plots/line_settling_time.png";
  if (!fs::exists(png)) GTEST_SKIP() << "gnuplot is not installed";
  const cartpole::testing::PngInfo info = cartpole::testing::inspect_png(png);
  EXPECT_TRUE(info.valid);
  EXPECT_GT(info.bytes, 10000u);
#ifdef CARTPOLE_HAVE_STB
  EXPECT_GT(info.ink, 0.01);
  EXPECT_GT(info.colours, 4u);
#endif
}

// A grid over initial.theta with Monte Carlo pole masses; returns the folder.
std::string grid_with_samples(const std::string& name, const std::string& points, const std::string& samples) {
  const std::string out = fresh_dir(name);
  EXPECT_EQ(run_cli({"sweep", cartpole::testing::kPaperScenario, "--controllers", "aftsmc-do", "--plant", "paper",
                     "--set", "sim.duration=1", "--grid", "initial.theta=0.1:0.3:" + points, "--random",
                     "truth.pole_mass=uniform(0.09,0.11)", "--samples", samples, "--metric", "iae", "--out", out})
                .exit_code,
            0);
  return out;
}

TEST(ReportSweepPlots, FewGridCellsGetAMonteCarloDistributionEachManyArePooled) {
  const std::string few = grid_with_samples("mc_cells_few", "2", "4");
  const std::string cells = read_file(few + "/plots/mc_cells_iae_aftsmc-do.gp");
  EXPECT_TRUE(has(cells, "4 Monte Carlo samples per grid cell")) << cells;
  EXPECT_TRUE(has(cells, "initial.theta = 0.1")) << cells;
  EXPECT_TRUE(has(cells, "initial.theta = 0.3")) << cells;
  EXPECT_EQ(cartpole::testing::line_count(read_file(few + "/plots/mc_cells_iae_aftsmc-do_0.csv")), 5);
  EXPECT_TRUE(has(read_file(few + "/plots/cdf_iae.gp"), "(pooled over 2 grid cells)"));

  const std::string many = grid_with_samples("mc_cells_many", "7", "2");
  EXPECT_FALSE(fs::exists(many + "/plots/mc_cells_iae_aftsmc-do.gp"));
  EXPECT_TRUE(has(read_file(many + "/plots/cdf_iae.gp"),
                  "(pooled over 7 grid cells; too many for one distribution each)"));
}

TEST(ReportSweepPlots, HeatMapLabelsAreSizedToTheirCellsAndDroppedWhenTheyDoNotFit) {
  const auto heatmap = [](const std::string& name, const std::string& nx, const std::string& ny) {
    const std::string out = fresh_dir(name);
    EXPECT_EQ(run_cli({"sweep", cartpole::testing::kPaperScenario, "--controllers", "aftsmc-do", "--plant", "paper",
                       "--set", "sim.duration=0.5", "--grid", "initial.theta=0.1:0.3:" + nx, "--grid",
                       "truth.pole_mass=0.09:0.11:" + ny, "--out", out})
                  .exit_code,
              0);
    return read_file(out + "/plots/heatmap_settling_time_aftsmc-do.gp");
  };
  const std::string small = heatmap("heat_small", "3", "3");
  EXPECT_TRUE(has(small, "labels font ',14' tc rgb '#202020'")) << small;  // large cells: the largest font
  EXPECT_TRUE(has(small, "labels font ',14' tc rgb '#ffffff'")) << small;  // and white on the dark ones
  const std::string dense = heatmap("heat_dense", "30", "4");
  EXPECT_FALSE(has(dense, "with labels")) << dense;  // 30 columns: a label would not fit
  // At most 8 tics per axis: 30 grid values give every 4th.
  const std::size_t at = dense.find("set xtics (");
  ASSERT_NE(at, std::string::npos);
  const std::string tics = dense.substr(at, dense.find(')', at) - at);
  EXPECT_EQ(std::count(tics.begin(), tics.end(), ','), 7) << tics;
}

TEST(ReportSweepPlots, AnUnknownMetricInTheListIsRefused) {
  const auto r = run_cli({"sweep", cartpole::testing::kPaperScenario, "--grid", "initial.theta=0.1:0.4:3",
                          "--metric", "iae,bogus", "--out", fresh_dir("bad_metric")});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(has(r.err, "bogus")) << r.err;
}

}  // namespace
}  // namespace cartpole::analysis

namespace cartpole::analysis {
namespace {

// The number after "set cbrange [0:" in a heat map's script.
double cbrange_top(const std::string& script) {
  const std::size_t at = script.find("set cbrange [0:");
  if (at == std::string::npos) return -1.0;
  return std::stod(script.substr(at + 15));
}

// The largest worst_settling_time of a heat map's data file.
double worst_in(const std::string& csv) {
  double top = 0.0;
  std::size_t line = csv.find('\n') + 1;
  while (line < csv.size()) {
    const std::size_t end = csv.find('\n', line);
    const std::string row = csv.substr(line, end - line);
    const std::string last = row.substr(row.rfind(',') + 1);
    if (last != "NaN") top = std::max(top, std::stod(last));
    line = end + 1;
  }
  return top;
}

TEST(ReportSweepPlots, TheHeatMapsOfOneSweepShareOneColourRangeAndHaveUnitsAndTwins) {
  const std::string out = fresh_dir("heat_shared");
  // AFTSMC-DO settles in about a second; passive never does (its cells are
  // the duration): one colour scale over both, the larger one's.
  ASSERT_EQ(run_cli({"sweep", cartpole::testing::kPaperScenario, "--controllers", "aftsmc-do,passive", "--plant",
                     "paper", "--set", "sim.duration=2", "--grid", "initial.theta=0.1:0.3:2", "--grid",
                     "truth.pole_mass=0.09:0.11:2", "--out", out})
                .exit_code,
            0);
  const std::string a = read_file(out + "/plots/heatmap_settling_time_aftsmc-do.gp");
  const std::string b = read_file(out + "/plots/heatmap_settling_time_passive.gp");
  const double worst_a = worst_in(read_file(out + "/plots/heatmap_settling_time_aftsmc-do.csv"));
  const double worst_b = worst_in(read_file(out + "/plots/heatmap_settling_time_passive.csv"));
  ASSERT_LT(worst_a, worst_b);
  EXPECT_DOUBLE_EQ(cbrange_top(a), worst_b) << a;
  EXPECT_DOUBLE_EQ(cbrange_top(b), worst_b) << b;
  // Axes in the keys' units, the key's underscore shown as it is.
  EXPECT_TRUE(has(a, "set xlabel 'initial.theta [rad]'")) << a;
  EXPECT_TRUE(has(a, "set ylabel 'truth.pole\\_mass [kg]'")) << a;
  if (!fs::exists(out + "/plots/heatmap_settling_time_passive.png")) GTEST_SKIP() << "gnuplot is not installed";
  for (const char* ext : {"svg", "pdf"}) {
    const std::string twin = read_file(out + "/plots/heatmap_settling_time_passive." + ext);
    EXPECT_TRUE(std::string(ext) == "svg" ? has(twin, "<svg") && has(twin, "</svg>") : twin.rfind("%PDF-", 0) == 0)
        << ext;
    EXPECT_FALSE(fs::exists(out + "/plots/heatmap_settling_time_passive." + ext + ".tmp"));
  }
}

TEST(ReportSweepPlots, AControllerWithoutTheMetricIsListedNotDropped) {
  const std::string out = fresh_dir("line_missing");
  // passive has no disturbance estimate: no delta_rms_error in any run.
  ASSERT_EQ(run_cli({"sweep", cartpole::testing::kPaperScenario, "--controllers", "aftsmc-do,passive", "--plant",
                     "paper", "--set", "sim.duration=1", "--grid", "initial.theta=0.1:0.3:3", "--metric",
                     "delta_rms_error", "--out", out})
                .exit_code,
            0);
  const std::string script = read_file(out + "/plots/line_delta_rms_error.gp");
  EXPECT_TRUE(has(script, "AFTSMC-DO median")) << script;
  EXPECT_TRUE(has(script, "NaN with points pt 2 ps 1.6 lw 2 lc rgb")) << script;
  EXPECT_TRUE(has(script, "title 'PASSIVE: no delta\\_rms\\_error in any run'")) << script;
  EXPECT_TRUE(has(script, "set xlabel 'initial.theta [rad]'")) << script;
  EXPECT_TRUE(has(script, "set ylabel 'delta\\_rms\\_error [rad/s^2]")) << script;
  if (!fs::exists(out + "/plots/line_delta_rms_error.png")) GTEST_SKIP() << "gnuplot is not installed";
  EXPECT_GT(fs::file_size(out + "/plots/line_delta_rms_error.svg"), 1000U);
}

}  // namespace
}  // namespace cartpole::analysis
