// Figure labels come from the scenario that ran: the paper's equation
// numbers only for the paper's components, cart figures only on plants with
// a cart, track and saturation limits only when they are set.
#include <gtest/gtest.h>

#include "cartpole/analysis/compare_figures.h"
#include "cartpole/analysis/compare_report.h"
#include "report_fixture.h"
#include "test_analysis_png.h"

namespace cartpole::analysis {
namespace {

using testing::build_report_dir;
using testing::has;

const CompareFigure* find_figure(const ComparePlan& plan, const std::string& name) {
  for (const CompareFigure& f : plan.figures) {
    if (f.figure.name == name) return &f;
  }
  return nullptr;
}

std::string titles(const CompareFigure& f) {
  std::string out;
  for (const PlotPanel& p : f.figure.panels) {
    for (const PlotSeries& s : p.series) out += s.title + "\n";
  }
  return out;
}

TEST(ReportLabels, AConstantReferenceHasNoEquationNumber) {
  const std::string dir = build_report_dir("labels_constant", {"aftsmc-do", "afotvsmc"}, {"paper", "exact"},
                                           {"sim.duration=1", "reference.kind=constant", "reference.constant.value=0.1"});
  const ComparePlan plan = plan_compare_figures(read_compare_set(dir));
  for (const CompareFigure& f : plan.figures) {
    EXPECT_FALSE(has(gnuplot_script(f.figure), "(34)")) << f.figure.name;
  }
  const CompareFigure* theta = find_figure(plan, "fig2_theta_paper");
  ASSERT_NE(theta, nullptr);
  EXPECT_TRUE(has(titles(*theta), "reference θ_d\n")) << titles(*theta);
  (void)write_compare_figures(dir);
  EXPECT_FALSE(has(compare_report_markdown(dir), "(34)"));
}

TEST(ReportLabels, ThePaperReferenceKeepsItsEquation) {
  const std::string dir = build_report_dir("labels_paper", {"aftsmc-do"}, {"paper"}, {"sim.duration=1"});
  const ComparePlan plan = plan_compare_figures(read_compare_set(dir));
  const CompareFigure* theta = find_figure(plan, "fig2_theta_paper");
  ASSERT_NE(theta, nullptr);
  EXPECT_TRUE(has(titles(*theta), "reference θ_d (34)")) << titles(*theta);
  EXPECT_EQ(find_figure(plan, "fig_x_paper"), nullptr);  // the paper plant has no cart
  const CompareFigure* u = find_figure(plan, "fig5_u_paper");
  ASSERT_NE(u, nullptr);
  EXPECT_FALSE(has(titles(*u), "saturation"));  // u_max = 0: no limit to draw
}

TEST(ReportLabels, CartFiguresWithTrackLimitsAndTheSaturationLimit) {
  const std::string dir = build_report_dir("labels_cart", {"aftsmc-do", "afotvsmc"}, {"paper", "exact"},
                                           {"sim.duration=1.5", "actuator.u_max=30", "track.half_length=2"});
  const ComparePlan plan = plan_compare_figures(read_compare_set(dir));
  EXPECT_EQ(find_figure(plan, "fig_x_paper"), nullptr);
  const CompareFigure* x = find_figure(plan, "fig_x_exact");
  ASSERT_NE(x, nullptr);
  EXPECT_TRUE(has(titles(*x), "track limits ±2 m")) << titles(*x);
  EXPECT_TRUE(has(titles(*x), "AFTSMC-DO"));
  EXPECT_TRUE(has(x->caption, "track.half_length"));
  EXPECT_NE(find_figure(plan, "fig_x_dot_exact"), nullptr);
  for (const char* name : {"fig5_u_paper", "fig5_u_exact"}) {
    const CompareFigure* u = find_figure(plan, name);
    ASSERT_NE(u, nullptr) << name;
    EXPECT_TRUE(has(titles(*u), "saturation ±30 N")) << titles(*u);
  }
  const CompareFiguresResult r = write_compare_figures(dir);
  if (r.gnuplot_missing) GTEST_SKIP() << "gnuplot is not installed";
  for (const DrawResult& d : r.drawn) {
    if (!has(d.png, "fig_x")) continue;
    const cartpole::testing::PngInfo png = cartpole::testing::inspect_png(d.png);
    EXPECT_TRUE(png.valid) << d.png;
    EXPECT_GT(png.bytes, 10000u) << d.png;
#ifdef CARTPOLE_HAVE_STB
    EXPECT_GT(png.ink, 0.01) << d.png;
    EXPECT_GT(png.colours, 4u) << d.png;
#endif
  }
  EXPECT_TRUE(has(compare_report_markdown(dir), "](figures/fig_x_exact.png)"));
}

}  // namespace
}  // namespace cartpole::analysis
