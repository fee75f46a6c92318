// Generated Markdown is valid: pipes in cells are escaped and every table of
// report.md, compare.md and fixed_time.md has one cell count throughout.
#include <filesystem>

#include <gtest/gtest.h>

#include "cartpole/analysis/compare_report.h"
#include "cartpole/analysis/fixed_time_study.h"
#include "cartpole/analysis/markdown.h"
#include "cartpole/analysis/progress.h"
#include "cartpole/app/validate.h"
#include "cartpole/base/atomic_file.h"
#include "cli_runner.h"
#include "report_fixture.h"

namespace cartpole::analysis {
namespace {

namespace fs = std::filesystem;

std::string problems_of(const std::string& md) {
  std::string out;
  for (const std::string& p : md_table_problems(md)) out += p + "\n";
  return out;
}

std::size_t table_count(const std::string& md) {
  std::size_t n = 0;
  std::size_t at = 0;
  while ((at = md.find("\n|---", at)) != std::string::npos) {
    ++n;
    ++at;
  }
  return n;
}

TEST(ReportMarkdown, EveryTableOfTheValidateReportIsWellFormed) {
  const std::string md = validate_bullet(CartPoleParams{}, 1e-3, 1.0).table();
  EXPECT_EQ(table_count(md), 1u);
  EXPECT_EQ(problems_of(md), "") << md;
}

TEST(ReportMarkdown, CellsEscapePipes) {
  EXPECT_EQ(md_cell("max |u| [N]"), "max \\|u\\| [N]");
  EXPECT_EQ(md_cell("a\nb"), "a b");
  EXPECT_EQ(md_cell("already \\| escaped"), "already \\| escaped");
  EXPECT_EQ(md_row_cells("| a | max \\|u\\| | c |").size(), 3u);
}

TEST(ReportMarkdown, TheCheckerFindsBrokenTables) {
  EXPECT_TRUE(md_table_problems("| a | b |\n|---|---|\n| 1 | 2 |\n").empty());
  EXPECT_EQ(md_table_problems("| a | b |\n|---|---|\n| |e1| | 2 |\n").size(), 1u);
  EXPECT_EQ(md_table_problems("| a | b |\n| 1 | 2 |\n").size(), 1u);
  EXPECT_TRUE(md_table_problems("```\n| a |\n| b | c |\n```\n").empty());
}

TEST(ReportMarkdown, EveryTableOfReportAndCompareMdIsWellFormed) {
  const std::string dir = cartpole::testing::fresh_dir("md_compare");
  const auto r = cartpole::testing::run_cli({"compare", testing::kPaperScenario, "--plants", "paper,exact", "--set",
                                             "sim.duration=0.5", "--set", "actuator.u_max=30", "--out", dir});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* file : {"/report.md", "/compare.md"}) {
    const std::string md = read_file(dir + file);
    EXPECT_GE(table_count(md), 2u) << file;
    EXPECT_EQ(problems_of(md), "") << file;
  }
}

TEST(ReportMarkdown, EveryTableOfTheFixedTimeReportIsWellFormed) {
  FixedTimeOptions o;
  o.scenario_path = testing::kPaperScenario;
  o.overrides = {"sim.duration=1"};
  o.plant = "paper";
  o.boxes = {{0.3, 0.3}};
  o.points = 2;
  o.jobs = 2;
  ProgressLine quiet("test", 8, false);
  const FixedTimeStudy st = run_fixed_time_study(o, quiet);
  const fs::path dir = ::cartpole::testing::fresh_dir("report_md_fixed_time");
  (void)write_fixed_time_outputs(dir.string(), st);
  const std::string md = read_file((dir / "fixed_time.md").string());
  EXPECT_GE(table_count(md), 1u);
  EXPECT_EQ(problems_of(md), "");
}

}  // namespace
}  // namespace cartpole::analysis
