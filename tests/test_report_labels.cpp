// Figure labels come from the scenario that ran: the paper's equation
// numbers only for the paper's components, cart figures only on plants with
// a cart, track and saturation limits only when they are set.
#include <gtest/gtest.h>

#include "cartpole/analysis/compare_figures.h"
#include "cartpole/analysis/compare_report.h"
#include "cartpole/base/atomic_file.h"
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

namespace cartpole::analysis {
namespace {

TEST(ReportLabels, StatusesAreShownAsSpeltAndFig6ShowsTheLumpedDeltaBesideThePapers) {
  // A 5 cm track: both runs end as track_limit on the exact plant.
  const std::string dir = build_report_dir("labels_escaped", {"aftsmc-do", "afotvsmc"}, {"paper", "exact"},
                                           {"sim.duration=1", "track.half_length=0.05"});
  const ComparePlan plan = plan_compare_figures(read_compare_set(dir));
  const CompareFigure* theta = find_figure(plan, "fig2_theta_exact");
  ASSERT_NE(theta, nullptr);
  EXPECT_TRUE(has(titles(*theta), "AFTSMC-DO (track\\_limit)")) << titles(*theta);
  const CompareFigure* delta = find_figure(plan, "fig6_delta_paper");
  ASSERT_NE(delta, nullptr);
  EXPECT_TRUE(has(titles(*delta), "paper's Δ (33), AFTSMC-DO run")) << titles(*delta);
  EXPECT_TRUE(has(titles(*delta), "lumped Δ (the verdict's), AFTSMC-DO")) << titles(*delta);
  EXPECT_TRUE(has(titles(*delta), "estimate (16), AFTSMC-DO")) << titles(*delta);
  const CompareFiguresResult r = write_compare_figures(dir);
  if (r.gnuplot_missing) GTEST_SKIP() << "gnuplot is not installed";
  ASSERT_TRUE(r.failed.empty()) << r.failed.front();
  // Every figure has its SVG and PDF twins beside the PNG, and the legend stands outside the axes.
  for (const DrawResult& d : r.drawn) {
    EXPECT_TRUE(d.rendered) << d.png;
    const std::string svg = read_file(d.svg);
    EXPECT_TRUE(has(svg, "<svg") && has(svg, "</svg>")) << d.svg;
    EXPECT_EQ(read_file(d.pdf).rfind("%PDF-", 0), 0U) << d.pdf;
    EXPECT_TRUE(has(read_file(d.script), "set rmargin at screen 0.74")) << d.script;
  }
  // The SVG shows the status as spelt: no subscript where the underscore was.
  std::string theta_svg;
  for (const DrawResult& d : r.drawn) {
    if (has(d.svg, "fig2_theta_exact")) theta_svg = read_file(d.svg);
  }
  EXPECT_TRUE(has(theta_svg, "AFTSMC-DO (track_limit)")) << "the legend text in the SVG";
}

}  // namespace
}  // namespace cartpole::analysis
