// A 1-D sweep plots each chosen metric against its parameter: median, the
// p5-p95 band, per controller, with stopped and unsettled rows marked.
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

TEST(ReportSweepPlots, AnUnknownMetricInTheListIsRefused) {
  const auto r = run_cli({"sweep", cartpole::testing::kPaperScenario, "--grid", "initial.theta=0.1:0.4:3",
                          "--metric", "iae,bogus", "--out", fresh_dir("bad_metric")});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(has(r.err, "bogus")) << r.err;
}

}  // namespace
}  // namespace cartpole::analysis
