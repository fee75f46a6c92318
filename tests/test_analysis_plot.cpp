// gnuplot scripts: columns found from the CSV header, quoting, the script a
// user can rerun, and a PNG that is really drawn when gnuplot is installed.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "cartpole/analysis/plot.h"
#include "cartpole/base/atomic_file.h"
#include "cartpole/base/errors.h"
#include "test_analysis_png.h"
#include "fresh_dir.h"

namespace cartpole::analysis {
namespace {

namespace fs = std::filesystem;

std::string fresh_dir(const std::string& name) {
  const fs::path dir = ::cartpole::testing::fresh_dir("plot_" + name);
  fs::create_directories(dir);
  return dir.string();
}

TEST(Plot, ColumnsComeFromTheHeaderNames) {
  const std::string dir = fresh_dir("columns");
  // A file whose columns are in another order than this build's.
  write_file_atomically(dir + "/old.csv", "t,theta,u,theta_ref\n0,1,2,3\n");
  EXPECT_EQ(csv_column(dir + "/old.csv", Column::kT), 1);
  EXPECT_EQ(csv_column(dir + "/old.csv", Column::kTheta), 2);
  EXPECT_EQ(csv_column(dir + "/old.csv", Column::kU), 3);
  EXPECT_EQ(csv_column(dir + "/old.csv", "theta_ref"), 4);
  try {
    (void)csv_column(dir + "/old.csv", "s");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no column 's'"), std::string::npos) << e.what();
  }
  // This build's trajectory header: the column number is the Column index + 1.
  std::string header;
  for (std::size_t i = 0; i < kBaseColumnCount; ++i) {
    if (i > 0) header += ',';
    header += kBaseColumnNames[i];
  }
  write_file_atomically(dir + "/new.csv", header + "\n");
  for (Column c : {Column::kTheta, Column::kThetaDot, Column::kU, Column::kThetaMeas, Column::kBRegularized}) {
    EXPECT_EQ(csv_column(dir + "/new.csv", c), static_cast<int>(c) + 1);
  }
}

TEST(Plot, ScriptReadsCsvAndWritesItsOwnPngUnlessToldOtherwise) {
  Figure f;
  f.name = "demo";
  f.title = "It's a demo";
  f.panels.push_back({"", "time t [s]", "θ [rad]", {"set xrange [0:1]"},
                      {{"../run/trajectory.csv", "1:4", "AFTSMC-DO", "lines lw 2 lc rgb '#1f77b4'"}}});
  const std::string s = gnuplot_script(f);
  std::printf("%s", s.c_str());
  EXPECT_NE(s.find("set datafile separator ','"), std::string::npos);
  EXPECT_NE(s.find("if (!exists(\"outfile\")) outfile = 'demo.png'"), std::string::npos);
  EXPECT_NE(s.find("set terminal pngcairo size 1000,600"), std::string::npos);
  EXPECT_NE(s.find("plot '../run/trajectory.csv' using 1:4 with lines lw 2 lc rgb '#1f77b4' title 'AFTSMC-DO'"),
            std::string::npos);
  EXPECT_NE(s.find("set title 'It''s a demo'"), std::string::npos);
  EXPECT_NE(s.find("set ylabel 'θ [rad]'"), std::string::npos);
  EXPECT_EQ(gnuplot_quote("a'b"), "'a''b'");
}

TEST(Plot, DrawsANonTrivialPngAtomically) {
  const std::string dir = fresh_dir("draw");
  std::string csv = "t,theta\n";
  for (int k = 0; k <= 200; ++k) csv += std::to_string(0.01 * k) + "," + std::to_string(std::sin(0.05 * k)) + "\n";
  write_file_atomically(dir + "/data.csv", csv);
  Figure f;
  f.name = "sine";
  f.title = "A sine";
  f.panels.push_back({"", "time t [s]", "θ [rad]", {}, {{"data.csv", "1:2", "sin", "lines lw 2 lc rgb '#d62728'"}}});
  const Gnuplot gnuplot;
  const DrawResult r = gnuplot.draw(dir, f);
  EXPECT_TRUE(fs::exists(dir + "/sine.gp"));
  EXPECT_FALSE(fs::exists(dir + "/sine.png.tmp"));
  if (!gnuplot.available()) {
    std::printf("gnuplot missing: %s\n", Gnuplot::missing_message().c_str());
    EXPECT_FALSE(r.rendered);
    EXPECT_NE(Gnuplot::missing_message().find("apt-get install gnuplot-nox"), std::string::npos);
    GTEST_SKIP() << "gnuplot is not installed";
  }
  ASSERT_TRUE(r.rendered);
  const testing::PngInfo png = testing::inspect_png(r.png);
  std::printf("sine.png: %ux%u px, %ju bytes, ink %.3f, %zu colours sampled\n", png.width, png.height, png.bytes,
              png.ink, png.colours);
  EXPECT_TRUE(png.valid);
  EXPECT_EQ(png.width, 1000u);
  EXPECT_EQ(png.height, 600u);
  EXPECT_GT(png.bytes, 5000u);
#ifdef CARTPOLE_HAVE_STB
  EXPECT_GT(png.ink, 0.005);
  EXPECT_LT(png.ink, 0.5);
  EXPECT_GT(png.colours, 3u);
#endif
}

TEST(Plot, GnuplotErrorsAreReportedAndLeaveNoPng) {
  const Gnuplot gnuplot;
  if (!gnuplot.available()) GTEST_SKIP() << "gnuplot is not installed";
  const std::string dir = fresh_dir("error");
  Figure f;
  f.name = "broken";
  f.panels.push_back({"", "x", "y", {"set nonsense"}, {{"missing.csv", "1:2", "x", "lines"}}});
  try {
    (void)gnuplot.draw(dir, f);
    ADD_FAILURE() << "gnuplot accepted a broken script";
  } catch (const std::runtime_error& e) {
    std::printf("%s\n", e.what());
    EXPECT_NE(std::string(e.what()).find("gnuplot failed on"), std::string::npos);
  }
  EXPECT_FALSE(fs::exists(dir + "/broken.png"));
  EXPECT_FALSE(fs::exists(dir + "/broken.png.tmp"));
}

// Figures drawn two gnuplots at a time: every good figure is drawn, the
// broken one (second of four) costs only itself, outcomes keep the order.
TEST(Plot, DrawAllDrawsInParallelAndKeepsEachFiguresOutcome) {
  const Gnuplot gnuplot;
  if (!gnuplot.available()) GTEST_SKIP() << "gnuplot is not installed";
  const std::string dir = fresh_dir("draw_all");
  write_file_atomically(dir + "/data.csv", "t,y\n0,0\n1,1\n2,4\n");
  std::vector<Figure> figures(4);
  for (std::size_t i = 0; i < figures.size(); ++i) {
    figures[i].name = "figure" + std::to_string(i);
    figures[i].panels.push_back({"", "t", "y", {}, {{"data.csv", "1:2", "y", "lines"}}});
  }
  figures[1].panels[0].settings = {"set nonsense"};
  write_file_atomically(dir + "/figure1.png", "stale");
  const std::vector<DrawOutcome> outcomes = gnuplot.draw_all(dir, figures, 2);
  ASSERT_EQ(outcomes.size(), 4U);
  for (std::size_t i = 0; i < outcomes.size(); ++i) {
    const std::string png = dir + "/figure" + std::to_string(i) + ".png";
    EXPECT_EQ(outcomes[i].result.png, png);
    if (i == 1) {
      std::printf("%s\n", outcomes[i].error.c_str());
      EXPECT_NE(outcomes[i].error.find("gnuplot failed on " + dir + "/figure1.gp"), std::string::npos);
      EXPECT_FALSE(outcomes[i].result.rendered);
      EXPECT_FALSE(fs::exists(png)) << "a failed figure leaves no PNG, not even an old one";
    } else {
      EXPECT_EQ(outcomes[i].error, "");
      EXPECT_TRUE(outcomes[i].result.rendered);
      EXPECT_GT(fs::file_size(png), 1000U);
    }
  }
}

TEST(Plot, WithoutGnuplotOnPathTheScriptIsStillWritten) {
  const char* old = std::getenv("PATH");
  const std::string saved = old ? old : "";
  setenv("PATH", "/nonexistent", 1);
  const Gnuplot missing;
  setenv("PATH", saved.c_str(), 1);
  EXPECT_FALSE(missing.available());
  const std::string dir = fresh_dir("nognuplot");
  Figure f;
  f.name = "later";
  f.panels.push_back({"", "x", "y", {}, {{"d.csv", "1:2", "x", "lines"}}});
  const DrawResult r = missing.draw(dir, f);
  EXPECT_FALSE(r.rendered);
  EXPECT_TRUE(fs::exists(dir + "/later.gp"));
  EXPECT_FALSE(fs::exists(dir + "/later.png"));
}

}  // namespace
}  // namespace cartpole::analysis
