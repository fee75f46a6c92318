// The registries as the command line shows them: `list --json`, --help and
// the unknown-name message all name every registered component.
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cartpole/app/json_text.h"
#include "cartpole/app/builtin_registry.h"
#include "cli_runner.h"

namespace cartpole {
namespace {

using testing::run_cli;

TEST(RegistryCli, ListJsonHelpAndErrorsNameEveryComponent) {
  const auto list = run_cli({"list", "--json"});
  ASSERT_EQ(list.exit_code, 0) << list.err;
  const auto doc = parse_json(list.out);
  const auto run_help = run_cli({"run", "--help"});
  const auto bad = run_cli({"run", testing::kPaperScenario, "--controller", "mpc"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(testing::line_count(bad.err), 1) << bad.err;
  const Registry& r = *builtin_registry();
  for (const ControllerEntry& e : r.controllers.entries()) {
    ASSERT_TRUE(doc["controllers"].contains(e.name)) << e.name;
    EXPECT_EQ(doc["controllers"][e.name]["description"], e.description);
    EXPECT_EQ(doc["controllers"][e.name]["params"].size(), describe_keys(e.params).size());
    EXPECT_NE(run_help.out.find(e.name), std::string::npos) << e.name;
    EXPECT_NE(bad.err.find("\"" + e.name + "\""), std::string::npos) << e.name;
  }
  for (const PlantEntry& e : r.plants.entries()) {
    EXPECT_TRUE(doc["plants"].contains(e.name)) << e.name;
    EXPECT_NE(run_help.out.find(e.name), std::string::npos) << e.name;
  }
  for (const ReferenceEntry& e : r.references.entries()) EXPECT_TRUE(doc["references"].contains(e.name));
  for (const DisturbanceEntry& e : r.disturbances.entries()) EXPECT_TRUE(doc["disturbances"].contains(e.name));
  EXPECT_EQ(doc["controllers"]["aftsmc-do"]["signals"][1]["name"], "sigma");
  const auto unknown_kind = run_cli({"list", "observers"});
  EXPECT_EQ(unknown_kind.exit_code, 2);
}

}  // namespace
}  // namespace cartpole
