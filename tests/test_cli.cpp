// The cartpole program: exit codes, one-line errors, files written atomically.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cartpole/app/json_text.h"
#include "cli_runner.h"

namespace cartpole {
namespace {

namespace fs = std::filesystem;
using testing::run_cli;
using testing::fresh_dir;
using testing::line_count;
using testing::slurp;

const std::string& kPaper = testing::kPaperScenario;

TEST(Cli, RunWritesTheThreeFiles) {
  const std::string out = fresh_dir("run");
  const auto r = run_cli({"run", kPaper, "--plant", "paper", "--controller", "aftsmc-do", "--set",
                          "sim.duration=2", "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string csv = slurp(out + "/trajectory.csv");
  const std::string header = csv.substr(0, csv.find('\n'));
  // The loop's columns, what the controller measured, then its declared
  // signals under the names earlier runs used.
  EXPECT_EQ(header,
            "t,x,x_dot,theta,theta_dot,x_meas,x_dot_meas,theta_meas,theta_dot_meas,theta_ref,theta_ref_dot,"
            "u,u_command,delta,delta_lumped,b_regularized,s,sigma,rho_hat,delta_hat");
  const auto summary = parse_json(slurp(out + "/summary.json"));
  EXPECT_EQ(summary["status"], "ok");
  EXPECT_EQ(summary["controller"], "aftsmc-do");
  EXPECT_EQ(summary["plant"], "paper");
  EXPECT_EQ(summary["seed"], 0);
  for (const char* key : {"iae", "ise", "itae", "settling_time", "rms_e1_tail", "max_abs_e1_tail",
                          "max_abs_u", "u_energy", "u_total_variation", "delta_rms_error"}) {
    EXPECT_TRUE(summary["metrics"].contains(key)) << key;
  }
  EXPECT_NE(slurp(out + "/scenario.toml").find("duration = 2.0"), std::string::npos);
  // The resolved scenario repeats the run exactly.
  const std::string again = fresh_dir("run_again");
  ASSERT_EQ(run_cli({"run", out + "/scenario.toml", "--out", again}).exit_code, 0);
  EXPECT_EQ(slurp(out + "/trajectory.csv"), slurp(again + "/trajectory.csv"));
  EXPECT_EQ(slurp(out + "/summary.json"), slurp(again + "/summary.json"));
}

TEST(Cli, BadInputGivesExitTwoAndOneLineAndNoFiles) {
  struct Case {
    std::vector<std::string> args;
    std::string expected;
  };
  const std::string out = fresh_dir("bad");
  const std::string bad_file = fresh_dir("bad_file") + ".toml";
  {
    std::ofstream f(bad_file);
    f << "[nominal]\npole_mass = -0.1\n";
  }
  const std::vector<Case> cases = {
      {{"run", kPaper, "--set", "sim.durration=3", "--out", out}, "unknown key 'sim.durration'"},
      {{"run", kPaper, "--set", "controller.aftsmc-do.gamma1=1", "--out", out},
       "controller.aftsmc-do.gamma1=1: must be a finite number in (0, 1)"},
      {{"run", kPaper, "--set", "initial.theta=nan", "--out", out}, "initial.theta=nan: must be a finite number"},
      {{"run", kPaper, "--set", "sim.duration=ten", "--out", out}, "sim.duration=ten: is not a number"},
      {{"run", bad_file, "--out", out}, "nominal.pole_mass = -0.1: must be a finite number in (0, inf)"},
      {{"run", "/nonexistent/paper.toml", "--out", out}, "/nonexistent/paper.toml: cannot open file"},
      {{"run", kPaper, "--plant", "mujoco", "--out", out}, "--plant mujoco: must be one of"},
  };
  for (const Case& c : cases) {
    const auto r = run_cli(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.expected;
    EXPECT_EQ(line_count(r.err), 1) << r.err;
    EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out)) << "bad input must write nothing";
  }
}

TEST(Cli, DivergedRunExitsThreeWithSummary) {
  const std::string out = fresh_dir("diverged");
  const auto r = run_cli({"run", kPaper, "--set", "sim.max_abs_u=30", "--out", out});
  EXPECT_EQ(r.exit_code, 3);
  const auto summary = parse_json(slurp(out + "/summary.json"));
  EXPECT_EQ(summary["status"], "diverged");
  EXPECT_TRUE(summary["diverged_at"].is_number());
  EXPECT_NE(summary["reason"].get<std::string>().find("sim.max_abs_u"), std::string::npos);
  for (const auto& entry : fs::directory_iterator(out)) {
    EXPECT_NE(entry.path().extension(), ".tmp") << entry.path();
  }
}

TEST(Cli, TruthComesFromTheUrdfUnlessOverridden) {
  const std::string out = fresh_dir("truth");
  ASSERT_EQ(run_cli({"run", kPaper, "--plant", "bullet", "--set", "sim.duration=0.5", "--out", out}).exit_code, 0);
  const std::string resolved = slurp(out + "/scenario.toml");
  EXPECT_NE(resolved.find("cart_mass = 1.0  # kg"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("pole_length = 0.5  # m (full length 2l)"), std::string::npos);
  const std::string heavy = fresh_dir("truth_heavy");
  ASSERT_EQ(run_cli({"run", kPaper, "--plant", "bullet", "--set", "sim.duration=0.5", "--set",
                     "truth.pole_mass=0.12", "--out", heavy})
                .exit_code,
            0);
  EXPECT_NE(slurp(heavy + "/scenario.toml").find("pole_mass = 0.12  # kg"), std::string::npos);
  EXPECT_NE(slurp(out + "/trajectory.csv"), slurp(heavy + "/trajectory.csv"));
  const auto bad = run_cli({"run", kPaper, "--set", "truth.urdf=/nonexistent.urdf", "--out", fresh_dir("no_urdf")});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("/nonexistent.urdf"), std::string::npos) << bad.err;
  EXPECT_EQ(line_count(bad.err), 1) << bad.err;
}

TEST(Cli, CompareWritesEveryRunAndTheTables) {
  const std::string out = fresh_dir("compare");
  const auto r = run_cli({"compare", kPaper, "--controllers", "aftsmc-do,afotvsmc", "--plants", "paper,bullet",
                          "--set", "sim.duration=2", "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* dir : {"aftsmc-do-paper", "aftsmc-do-bullet", "afotvsmc-paper", "afotvsmc-bullet"}) {
    EXPECT_TRUE(fs::exists(out + "/" + dir + "/summary.json")) << dir;
  }
  const auto doc = parse_json(slurp(out + "/compare.json"));
  EXPECT_EQ(doc["runs"].size(), 4u);
  ASSERT_EQ(doc["divergence"].size(), 2u);
  EXPECT_EQ(doc["divergence"][0]["reference_plant"], "paper");
  EXPECT_EQ(doc["divergence"][0]["engine_plant"], "bullet");
  EXPECT_NE(slurp(out + "/compare.md").find("## Model vs engine"), std::string::npos);
  const auto bad = run_cli({"compare", kPaper, "--controllers", "aftsmc-do,mpc", "--out", fresh_dir("compare_bad")});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--controllers mpc: must be one of"), std::string::npos) << bad.err;
}

// Every file of a folder, its bytes; a PDF's /CreationDate (the moment
// gnuplot drew it, a timing) masked.
std::map<std::string, std::string> folder_bytes(const std::string& dir) {
  static const std::regex creation_date("/CreationDate \\(D:[0-9]+Z?\\)");
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    std::string bytes = slurp(e.path().string());
    if (e.path().extension() == ".pdf") bytes = std::regex_replace(bytes, creation_date, "/CreationDate ()");
    files[fs::relative(e.path(), dir).string()] = std::move(bytes);
  }
  return files;
}

// compare --jobs runs the controller x plant x seed runs on worker threads:
// every file (the runs, the seeds' folders, compare.json, the report, the
// figures) is the same byte for byte with 1 or 3 of them.
TEST(Cli, CompareWritesTheSameBytesWhateverTheJobs) {
  std::map<std::string, std::string> outputs[2];
  std::string printed[2];
  for (int j = 0; j < 2; ++j) {
    const std::string out = fresh_dir(j == 0 ? "compare_jobs1" : "compare_jobs3");
    const auto r = run_cli({"compare", kPaper, "--plants", "paper,exact", "--seeds", "2", "--set", "sim.duration=1",
                            "--jobs", j == 0 ? "1" : "3", "--out", out});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    outputs[j] = folder_bytes(out);
    printed[j] = r.out.substr(0, r.out.rfind("-> "));  // the last line names the folder
  }
  EXPECT_TRUE(outputs[0].count("seeds/1/afotvsmc-exact/trajectory.csv")) << "no second seed's run";
  EXPECT_EQ(outputs[0].size(), outputs[1].size());
  for (const auto& [name, bytes] : outputs[0]) {
    const auto other = outputs[1].find(name);
    ASSERT_NE(other, outputs[1].end()) << name;
    EXPECT_TRUE(other->second == bytes) << name << " differs between --jobs 1 and --jobs 3";
  }
  EXPECT_EQ(printed[0], printed[1]);
  const auto bad = run_cli({"compare", kPaper, "--jobs", "0", "--out", fresh_dir("compare_jobs0")});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--jobs = 0: must be at least 1"), std::string::npos) << bad.err;
}

// compare --video writes three videos and reports them in this order: each
// controller's model-vs-engine overlay, then the controllers side by side on
// the engine plant.
TEST(Cli, CompareVideosAreAllWrittenAndReportedInOrder) {
  if (std::system("ffmpeg -version > /dev/null 2>&1") != 0) GTEST_SKIP() << "ffmpeg is not installed";
  const std::string out = fresh_dir("compare_video");
  const auto r = run_cli({"compare", kPaper, "--controllers", "aftsmc-do,afotvsmc", "--plants", "paper,exact",
                          "--set", "sim.duration=0.3", "--video", "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::size_t at = 0;
  for (const char* video : {"video-aftsmc-do-model-vs-engine", "video-afotvsmc-model-vs-engine",
                            "video-controllers-exact"}) {
    const std::string path = out + "/" + video + "/video.mp4";
    EXPECT_GT(fs::exists(path) ? fs::file_size(path) : 0, 1000U) << path;
    const std::size_t line = r.out.find("-> " + path, at);
    ASSERT_NE(line, std::string::npos) << video << " reported out of order:\n" << r.out;
    at = line;
  }
}

TEST(Cli, ValidatePassesAndPrintsItsTable) {
  const auto r = run_cli({"validate", "--duration", "2"});
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("| input gain at theta = 2.0 vs exact |"), std::string::npos);
  EXPECT_NE(r.out.find("all checks passed"), std::string::npos);
  const auto bad = run_cli({"validate", "--dt", "0"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--dt must be in (0, 0.01] s"), std::string::npos);
}

TEST(Cli, RunRendersFramesInOneGo) {
  const std::string out = fresh_dir("render");
  const auto r = run_cli({"run", kPaper, "--plant", "bullet", "--set", "sim.duration=0.25", "--render", "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // 0.25 s at 60 frames/s: frames at t = 0, 1/60, ..., 15/60.
  EXPECT_TRUE(fs::exists(out + "/frames/frame_000001.png"));
  EXPECT_TRUE(fs::exists(out + "/frames/frame_000016.png"));
  EXPECT_FALSE(fs::exists(out + "/frames/frame_000017.png"));
  EXPECT_FALSE(fs::exists(out + "/video.mp4"));
}

TEST(Cli, HelpOnEverySubcommand) {
  const auto top = run_cli({"--help"});
  EXPECT_EQ(top.exit_code, 0);
  EXPECT_NE(top.out.find("run"), std::string::npos);
  for (const char* cmd : {"run", "compare", "validate", "render"}) {
    const auto help = run_cli({cmd, "--help"});
    EXPECT_EQ(help.exit_code, 0) << cmd;
    EXPECT_NE(help.out.find("--out"), std::string::npos) << cmd;
  }
}

}  // namespace
}  // namespace cartpole
