// replay: a saved run re-run from its scenario.toml, byte for byte.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cartpole/app/json_text.h"
#include "cli_runner.h"

namespace cartpole {
namespace {

using testing::fresh_dir;
using testing::run_cli;
using testing::slurp;

TEST(Replay, AnUntouchedRunReplaysAndAnEditedCellIsFound) {
  const std::string out = fresh_dir("replay");
  ASSERT_EQ(run_cli({"run", testing::kPaperScenario, "--plant", "bullet", "--set", "sim.duration=1", "--out", out})
                .exit_code, 0);
  const auto summary = parse_json(slurp(out + "/summary.json"));
  for (const char* key : {"version", "scenario_hash", "bullet", "compiler", "platform"}) {
    EXPECT_TRUE(summary["provenance"].contains(key)) << key;
  }
  EXPECT_EQ(summary["provenance"]["bullet"], 324);
  EXPECT_EQ(summary["provenance"]["scenario_hash"].get<std::string>().rfind("fnv1a64:", 0), 0u);

  const auto same = run_cli({"replay", out});
  EXPECT_EQ(same.exit_code, 0) << same.err;
  EXPECT_NE(same.out.find("identical"), std::string::npos);

  // Line 5, cell 4 (theta): change its last digit.
  std::string csv = slurp(out + "/trajectory.csv");
  std::size_t line_start = 0;
  for (int i = 1; i < 5; ++i) line_start = csv.find('\n', line_start) + 1;
  std::size_t cell = line_start;
  for (int i = 1; i < 4; ++i) cell = csv.find(',', cell) + 1;
  const std::size_t cell_end = csv.find(',', cell);
  char& last = csv[cell_end - 1];
  last = last == '1' ? '2' : '1';
  std::ofstream(out + "/trajectory.csv", std::ios::binary) << csv;
  const auto edited = run_cli({"replay", out});
  EXPECT_EQ(edited.exit_code, 4) << edited.err;
  const std::string where = "trajectory.csv differs at line 5, column " + std::to_string(cell_end - line_start);
  EXPECT_NE(edited.err.find(where), std::string::npos) << edited.err;
}

}  // namespace
}  // namespace cartpole
