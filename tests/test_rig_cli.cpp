// `cartpole predict` and `cartpole identify` as a user runs them: exit codes,
// one-line errors that name what is wrong with nothing written, the outputs
// and the shape of `predict --json`; identify stopped by SIGINT or SIGTERM
// at an iteration's end. The exact plant keeps them quick; every path is
// absolute, so the tests run from any folder.
#include <signal.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_runner.h"

namespace cartpole {
namespace {

namespace fs = std::filesystem;
using testing::fresh_dir;
using testing::line_count;
using testing::slurp;

const std::string kRig = std::string(CARTPOLE_ASSET_DIR) + "/scenarios/rig-sensorsini.toml";

std::string recording(int i) {
  return std::string(CARTPOLE_ASSET_DIR) + "/recordings/Experiment-" + std::to_string(i) + ".csv";
}

// The rig's scenario names its URDF relative to the repository's root.
testing::CliResult run_rig(const std::vector<std::string>& args) {
  return testing::run_cli_in(fs::path(CARTPOLE_ASSET_DIR).parent_path().string(), args);
}

// Refused with exit 2 and one line on stderr that contains `names`; `out` not created.
void expect_refused(const std::vector<std::string>& args, const std::string& names, const std::string& out) {
  const testing::CliResult r = run_rig(args);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(line_count(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(names), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out)) << out;
}

TEST(PredictCli, PrintsThePooledErrorsAsJsonAndWritesItsFiles) {
  const std::string out = fresh_dir("predict_json");
  const auto r = run_rig({"predict", recording(0), recording(1), "--scenario", kRig, "--plant", "nominal,exact",
                          "--stride", "10", "--json", "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);  // stdout is the JSON and nothing else
  EXPECT_EQ(doc["horizons"], nlohmann::json({0.1, 0.2, 0.5}));
  ASSERT_EQ(doc["plants"].size(), 2u);
  for (const std::string model : {"nominal", "exact"}) {
    const auto& m = doc["plants"][model];
    ASSERT_EQ(m["theta_rmse"].size(), 3u) << model;
    ASSERT_EQ(m["x_rmse"].size(), 3u) << model;
    ASSERT_EQ(m["windows"].size(), 3u) << model;
    EXPECT_GT(m["windows"][0].get<int>(), 0) << model;
  }
  // The rig's drag is in the exact plant, not in the frictionless nominal model.
  for (int h = 0; h < 3; ++h) {
    EXPECT_LT(doc["plants"]["exact"]["x_rmse"][h].get<double>(), doc["plants"]["nominal"]["x_rmse"][h].get<double>());
  }
  const auto file = nlohmann::json::parse(slurp(out + "/predict.json"));
  EXPECT_EQ(file["plants"], doc["plants"]);
  ASSERT_EQ(file["recordings"].size(), 2u);
  EXPECT_EQ(file["recordings"][1]["recording"], recording(1));
  EXPECT_TRUE(fs::exists(out + "/prediction-error.csv"));
  const std::string md = slurp(out + "/predict.md");
  EXPECT_NE(md.find("against the recording (reality)"), std::string::npos) << md;
  EXPECT_NE(md.find("`nominal` vs `exact`"), std::string::npos) << md;
  EXPECT_TRUE(fs::exists(out + "/window-1.csv"));
}

TEST(PredictCli, RefusesBadInputWithOneLineAndWritesNothing) {
  const std::string root = fresh_dir("predict_refused");
  const std::string out = root + "/out";
  fs::create_directories(root);
  const std::string bad = root + "/bad.csv";
  std::ofstream(bad) << "time,angle,angleD,position,positionD,Q\n0,0,0,0,0,0\n0.02,0,0,abc,0,0\n";
  const std::vector<std::string> base{"predict", recording(0), "--scenario", kRig, "--out", out};
  const auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = base;
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  };
  expect_refused({"predict", recording(0), root + "/missing.csv", "--scenario", kRig, "--out", out}, "missing.csv",
                 out);
  expect_refused({"predict", bad, "--scenario", kRig, "--out", out}, "bad.csv:3", out);
  expect_refused(with({"--horizons", "0.2,0.1"}), "--horizons", out);
  expect_refused(with({"--stride", "0"}), "--stride", out);
  expect_refused(with({"--plant", "no-such-plant"}), "--plant", out);
  expect_refused(with({"--set", "controller.replay.x_column=pos"}), "'pos'", out);
}

TEST(IdentifyCli, FitsAGainAndWritesAScenarioThatPredictTakes) {
  const std::string root = fresh_dir("identify_gain");
  const std::string out = root + "/fit";
  const auto r = run_rig({"identify", recording(0), recording(1), "--holdout", recording(2), "--scenario", kRig,
                          "--plant", "exact", "--fit", "actuator.gain,truth.cart_viscous", "--stride", "10",
                          "--max-iterations", "5", "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("identify: iteration 1"), std::string::npos) << r.err;  // progress
  const auto doc = nlohmann::json::parse(slurp(out + "/identify.json"));
  EXPECT_EQ(doc["status"], "complete");
  ASSERT_EQ(doc["keys"].size(), 2u);
  EXPECT_EQ(doc["keys"][0]["key"], "actuator.gain");
  EXPECT_EQ(doc["keys"][1]["key"], "truth.cart_viscous");
  // The rig's cart is slower per unit command than the published values say
  // (docs/truth.md): the steady speed gain * u_max / c_x falls; the x error with it.
  const auto speed = [&](const char* which) {
    return doc["keys"][0][which].get<double>() / doc["keys"][1][which].get<double>();
  };
  EXPECT_LT(speed("fitted"), 0.9 * speed("prior"));
  EXPECT_LT(doc["fitting"]["after"]["x_rmse"][1].get<double>(), doc["fitting"]["before"]["x_rmse"][1].get<double>());
  EXPECT_LT(doc["final_cost"].get<double>(), doc["initial_cost"].get<double>());
  EXPECT_LT(doc["holdout"]["after"]["x_rmse"][1].get<double>(), doc["holdout"]["before"]["x_rmse"][1].get<double>());
  EXPECT_NE(slurp(out + "/identify.md").find("## Keys"), std::string::npos);
  EXPECT_TRUE(fs::exists(out + "/identify-error.csv"));
  // fitted.toml is a complete scenario: predict takes it.
  const auto p = run_rig({"predict", recording(2), "--scenario", out + "/fitted.toml", "--plant", "exact", "--json", "--out",
                          root + "/predict"});
  ASSERT_EQ(p.exit_code, 0) << p.err;
  EXPECT_NEAR(nlohmann::json::parse(p.out)["plants"]["exact"]["x_rmse"][1].get<double>(),
              doc["holdout"]["after"]["x_rmse"][1].get<double>(), 1e-9);  // the same truth, the same windows
}

TEST(IdentifyCli, RefusesBadInputWithOneLineAndWritesNothing) {
  const std::string out = fresh_dir("identify_refused") + "/out";
  const std::vector<std::string> base{"identify", recording(0), "--scenario", kRig, "--plant", "exact", "--out", out};
  const auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = base;
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  };
  expect_refused(with({"--fit", "truth.no_such_key"}), "truth.no_such_key", out);
  expect_refused(with({"--fit", "actuator.gain,actuator.gain"}), "given twice", out);
  expect_refused(with({"--horizon", "0.05"}), "--horizon", out);
  expect_refused(with({"--stride", "0"}), "--stride", out);
  expect_refused(with({"--holdout", fresh_dir("identify_refused") + "/gone.csv"}), "gone.csv", out);
}

class IdentifyInterrupt : public ::testing::TestWithParam<int> {};

TEST_P(IdentifyInterrupt, StopsAtAnIterationsEndWithNoFittedScenario) {
  const std::string out = fresh_dir("identify_interrupt_" + std::to_string(GetParam()));
  // Every row of twenty recordings: seconds per iteration, several iterations.
  std::vector<std::string> args{"identify"};
  for (int i = 0; i < 20; ++i) args.push_back(recording(i));
  for (const std::string a : {"--scenario", kRig.c_str(), "--plant", "exact", "--stride", "1", "--out", out.c_str()}) {
    args.push_back(a);
  }
  const auto running = testing::start_cli(args, "int_identify", fs::path(CARTPOLE_ASSET_DIR).parent_path().string());
  ASSERT_TRUE(testing::wait_until([&] { return slurp(running.err_path).find("iteration 0") != std::string::npos; }));
  kill(running.pid, GetParam());
  const testing::CliResult r = testing::wait_cli(running);
  EXPECT_FALSE(r.killed_by_test);
  EXPECT_EQ(r.exit_code, 128 + GetParam()) << r.err;
  EXPECT_NE(r.out.find("interrupted:"), std::string::npos) << r.out;
  const auto doc = nlohmann::json::parse(slurp(out + "/identify.json"));
  EXPECT_EQ(doc["status"], "interrupted");
  EXPECT_EQ(doc["keys"].size(), 5u);  // the rig's default keys, at the values reached
  EXPECT_GE(doc["iterations"].size(), 1u);
  EXPECT_NE(slurp(out + "/identify.md").find("interrupted"), std::string::npos);
  EXPECT_FALSE(fs::exists(out + "/fitted.toml"));
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
  }
}

INSTANTIATE_TEST_SUITE_P(Signals, IdentifyInterrupt, ::testing::Values(SIGINT, SIGTERM));

}  // namespace
}  // namespace cartpole
