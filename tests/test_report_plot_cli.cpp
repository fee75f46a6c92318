// cartpole plot: saved runs overlaid, the legend naming what differs.
#include <filesystem>

#include <gtest/gtest.h>

#include "cartpole/analysis/run_overlay.h"
#include "cartpole/base/atomic_file.h"
#include "cli_runner.h"
#include "test_analysis_png.h"

namespace cartpole::analysis {
namespace {

namespace fs = std::filesystem;
using cartpole::testing::fresh_dir;
using cartpole::testing::run_cli;

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::string saved_run(const std::string& name, const std::vector<std::string>& extra) {
  const std::string out = fresh_dir(name);
  std::vector<std::string> a = {"run", cartpole::testing::kPaperScenario, "--plant", "exact", "--set",
                                "sim.duration=1", "--out", out};
  a.insert(a.end(), extra.begin(), extra.end());
  const auto r = run_cli(a);
  EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 3) << r.err;  // 3: stopped early, the folder is written
  return out;
}

TEST(ReportPlotCli, TheLegendNamesWhatDiffers) {
  const std::string a = saved_run("overlay_a", {});
  const std::string b = saved_run("overlay_b", {"--set", "truth.pole_mass=0.13"});
  const std::string c = saved_run("overlay_c", {"--controller", "lqr"});
  const std::vector<std::string> labels = overlay_labels({a, b, c});
  ASSERT_EQ(labels.size(), 3u);
  EXPECT_TRUE(has(labels[0], "controller.name = aftsmc-do, truth.pole_mass = ")) << labels[0];
  EXPECT_FALSE(has(labels[0], "sim.")) << labels[0];  // the same in all three
  EXPECT_TRUE(has(labels[1], "truth.pole_mass = 0.13")) << labels[1];
  EXPECT_TRUE(has(labels[2], "controller.name = lqr")) << labels[2];
  EXPECT_FALSE(has(labels[0], "controller.lqr")) << labels[0];

  const std::string out = fresh_dir("overlay_out");
  const auto r = run_cli({"plot", a, b, c, "--signals", "theta,u,x", "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* s : {"theta", "u", "x"}) {
    const std::string gp = out + "/overlay_" + std::string(s) + ".gp";
    ASSERT_TRUE(fs::exists(gp)) << gp;
    EXPECT_TRUE(has(read_file(gp), "truth.pole\\_mass = 0.13")) << read_file(gp);
    const std::string png = out + "/overlay_" + std::string(s) + ".png";
    if (!fs::exists(png)) continue;  // no gnuplot
    const cartpole::testing::PngInfo info = cartpole::testing::inspect_png(png);
    EXPECT_TRUE(info.valid);
    EXPECT_GT(info.bytes, 10000u) << png;
#ifdef CARTPOLE_HAVE_STB
    EXPECT_GT(info.ink, 0.01) << png;
    EXPECT_GT(info.colours, 4u) << png;
#endif
  }
}

TEST(ReportPlotCli, GivenLabelsAndBadInput) {
  const std::string a = saved_run("overlay_la", {});
  const std::string b = saved_run("overlay_lb", {"--set", "sensor.theta_noise=0.001"});
  const std::string out = fresh_dir("overlay_labels");
  const auto r = run_cli({"plot", a, b, "--labels", "clean,noisy", "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(read_file(out + "/overlay_theta.gp"), "'noisy'"));
  EXPECT_EQ(run_cli({"plot", a, b, "--labels", "one", "--out", out}).exit_code, 2);
  const auto bad = run_cli({"plot", a, "--signals", "bogus", "--out", out});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_TRUE(has(bad.err, "--signals bogus")) << bad.err;
  EXPECT_EQ(run_cli({"plot", out + "/nothing", "--out", out}).exit_code, 2);
}

}  // namespace
}  // namespace cartpole::analysis
