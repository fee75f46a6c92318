// SIGINT and SIGTERM: stop before the work is done, keep what is finished,
// mark what is partial, leave no temporaries, exit 130 / 143. How fast the
// program stops depends on the machine's load, so no test measures it.
#include <signal.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cartpole/app/json_text.h"
#include "cli_runner.h"

namespace cartpole {
namespace {

namespace fs = std::filesystem;
using testing::fresh_dir;
using testing::line_count;
using testing::run_cli;
using testing::slurp;
using testing::wait_until;

// No staging folder or temporary anywhere under `root`.
void expect_no_temporaries(const std::string& root) {
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    const std::string name = e.path().filename().string();
    EXPECT_EQ(name.find(".staging."), std::string::npos) << e.path();
    EXPECT_EQ(name.find(".tmp."), std::string::npos) << e.path();
  }
}

// The staging folder a command writes `out` in (base/staged_dir.h), once it exists; else "".
std::string staging_of(const std::string& out) {
  const fs::path target(out);
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(target.parent_path(), ec)) {
    if (e.path().filename().string().rfind("." + target.filename().string() + ".staging.", 0) == 0) {
      return e.path().string();
    }
  }
  return "";
}

// Signals the process and returns its result; it must have stopped by itself.
testing::CliResult stop_with(const testing::RunningCli& running, int sig) {
  kill(running.pid, sig);
  const testing::CliResult r = testing::wait_cli(running);
  EXPECT_FALSE(r.killed_by_test) << "still running " << testing::kPatience.count() << " s after signal " << sig;
  return r;
}

class Interrupt : public ::testing::TestWithParam<int> {
 protected:
  int expected_exit() const { return 128 + GetParam(); }
};

TEST_P(Interrupt, ALongRunStopsWithAPartialSummary) {
  const std::string root = fresh_dir("interrupt_run_" + std::to_string(GetParam()));
  const std::string out = root + "/run";
  const auto running = testing::start_cli(
      {"run", testing::kPaperScenario, "--plant", "bullet", "--set", "sim.duration=2000", "--out", out}, "int_run");
  ASSERT_TRUE(wait_until([&] { return fs::exists(root + "/.run.lock") && !slurp(root + "/.run.lock").empty(); }));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const auto r = stop_with(running, GetParam());
  EXPECT_EQ(r.exit_code, expected_exit()) << r.err;
  const auto summary = parse_json(slurp(out + "/summary.json"));
  EXPECT_EQ(summary["status"], "interrupted");
  EXPECT_TRUE(summary["interrupted_at"].is_number());
  EXPECT_LT(summary["interrupted_at"].get<double>(), 2000.0);
  EXPECT_EQ(static_cast<int>(summary["samples"].get<std::size_t>()) + 1, line_count(slurp(out + "/trajectory.csv")));
  expect_no_temporaries(root);
}

TEST_P(Interrupt, ASweepStopsAndResumes) {
  const std::string out = fresh_dir("interrupt_sweep_" + std::to_string(GetParam()));
  const std::vector<std::string> args = {"sweep", testing::kPaperScenario, "--plant", "bullet", "--controllers",
                                         "aftsmc-do", "--grid", "initial.theta=-0.5:0.5:200", "--set",
                                         "sim.duration=2", "--no-plots", "--jobs", "2", "--out", out};
  const auto running = testing::start_cli(args, "int_sweep");
  const std::string pending = testing::pending_sweep_of(out);
  ASSERT_TRUE(wait_until([&] { return line_count(slurp(pending + "/rollouts.csv")) > 5; }));
  const auto r = stop_with(running, GetParam());
  EXPECT_EQ(r.exit_code, expected_exit()) << r.err;
  EXPECT_NE(r.out.find("interrupted:"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(pending + "/sweep.pending.json"));
  EXPECT_FALSE(fs::exists(out + "/sweep.csv"));
  expect_no_temporaries(out);
  expect_no_temporaries(pending);
  std::vector<std::string> resume = args;
  resume.push_back("--resume");
  const auto resumed = run_cli(resume);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(line_count(slurp(out + "/sweep.csv")), 201);
  EXPECT_FALSE(fs::exists(pending));
}

TEST_P(Interrupt, ARenderKeepsItsFinishedFrames) {
  const std::string root = fresh_dir("interrupt_render_" + std::to_string(GetParam()));
  const std::string run = root + "/run";
  ASSERT_EQ(run_cli({"run", testing::kPaperScenario, "--plant", "paper", "--set", "sim.duration=60", "--out", run})
                .exit_code, 0);
  const auto running = testing::start_cli({"render", run, "--frames", "--width", "64", "--height", "48", "--fps",
                                           "1000"}, "int_render");
  // The frames are staged until the render ends (render_runs.h).
  ASSERT_TRUE(wait_until([&] {
    const std::string staging = staging_of(run + "/frames");
    return !staging.empty() && fs::exists(staging + "/frame_000010.png");
  }));
  const auto r = stop_with(running, GetParam());
  EXPECT_EQ(r.exit_code, expected_exit()) << r.err;
  std::size_t frames = 0;
  for (const auto& e : fs::directory_iterator(run + "/frames")) frames += e.path().extension() == ".png";
  EXPECT_GE(frames, 10u);
  EXPECT_LT(frames, 60001u);
  for (std::size_t k = 1; k <= frames; ++k) {  // 1..k, no gap
    char name[32];
    std::snprintf(name, sizeof name, "/frame_%06zu.png", k);
    EXPECT_TRUE(fs::exists(run + "/frames" + name)) << name;
  }
  expect_no_temporaries(root);
}

// compare renders its videos side by side: one signal stops every render in
// flight, none starts after it, and no video is left half-written.
TEST_P(Interrupt, ACompareStopsAllItsVideos) {
  if (std::system("ffmpeg -version > /dev/null 2>&1") != 0) GTEST_SKIP() << "ffmpeg is not installed";
  const std::string out = fresh_dir("interrupt_compare_" + std::to_string(GetParam()));
  const auto running = testing::start_cli({"compare", testing::kPaperScenario, "--plants", "paper,exact", "--set",
                                           "sim.duration=8", "--video", "--out", out},
                                          "int_compare");
  const std::string first = out + "/video-aftsmc-do-model-vs-engine";
  // Drawn in the compare's staging folder, published when it stops.
  ASSERT_TRUE(wait_until([&] {
    const std::string staging = staging_of(out);
    return !staging.empty() && fs::exists(staging + "/video-aftsmc-do-model-vs-engine");
  }));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const auto r = stop_with(running, GetParam());
  EXPECT_EQ(r.exit_code, expected_exit()) << r.err;
  EXPECT_NE(r.out.find("(interrupted, no video): " + first), std::string::npos) << r.out;
  for (const char* video : {"video-aftsmc-do-model-vs-engine", "video-afotvsmc-model-vs-engine",
                            "video-controllers-exact"}) {
    EXPECT_FALSE(fs::exists(out + "/" + video + "/video.mp4")) << video;
  }
  EXPECT_TRUE(fs::exists(out + "/compare.md"));
  expect_no_temporaries(out);
}

// The processes whose working folder is `dir` (gnuplot runs in figures/).
std::vector<std::string> processes_in(const std::string& dir) {
  std::vector<std::string> found;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator("/proc", ec)) {
    std::error_code link_ec;
    const fs::path cwd = fs::read_symlink(e.path() / "cwd", link_ec);
    if (!link_ec && cwd == fs::path(dir)) found.push_back(e.path().filename().string());
  }
  return found;
}

// A signal while the figures are drawn stops the compare: the gnuplot
// processes (here one that would never finish) are ended, no other figure
// is started, and no report is written over a half-drawn set of figures.
TEST_P(Interrupt, ACompareStopsWhileDrawingItsFigures) {
  const std::string out = fresh_dir("interrupt_figures_" + std::to_string(GetParam()));
  const fs::path bin = fs::path(out + "-bin");
  fs::create_directories(bin);
  {
    std::ofstream(bin / "gnuplot") << "#!/bin/sh\nexec sleep 600\n";
  }
  fs::permissions(bin / "gnuplot", fs::perms::owner_all);
  const std::string saved_path = std::getenv("PATH") != nullptr ? std::getenv("PATH") : "";
  setenv("PATH", (bin.string() + ":" + saved_path).c_str(), 1);
  const auto running = testing::start_cli(
      {"compare", testing::kPaperScenario, "--plants", "paper", "--set", "sim.duration=0.5", "--out", out},
      "int_figures");
  setenv("PATH", saved_path.c_str(), 1);
  // Some gnuplot is running in figures/ of the compare's staging folder.
  std::string figures;
  ASSERT_TRUE(wait_until([&] {
    figures = staging_of(out) + "/figures";
    return !processes_in(figures).empty();
  }));
  const auto r = stop_with(running, GetParam());
  EXPECT_EQ(r.exit_code, expected_exit()) << r.err;
  EXPECT_NE(r.out.find("interrupted while drawing the figures"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out + "/report.md"));
  EXPECT_TRUE(wait_until([&] { return processes_in(figures).empty() && processes_in(out + "/figures").empty(); }))
      << "a gnuplot outlived the compare";
  fs::remove_all(bin);
}

// A compare on three worker threads, stopped while its runs are under way:
// it keeps the runs in order up to the first interrupted one, as one run
// after another would, and the folder holds exactly the run folders
// compare.json lists (the runs other threads had under way are not left
// unlisted beside them).
TEST_P(Interrupt, AParallelCompareHoldsTheRunsItLists) {
  const std::string out = fresh_dir("interrupt_jobs_" + std::to_string(GetParam()));
  const auto running = testing::start_cli({"compare", testing::kPaperScenario, "--plants", "paper,exact", "--seeds",
                                           "2", "--jobs", "3", "--set", "sim.duration=3000", "--out", out},
                                          "int_jobs");
  // Three runs under way (each in its own staging folder) in the compare's staging folder.
  ASSERT_TRUE(wait_until([&] {
    const std::string staging = staging_of(out);
    if (staging.empty()) return false;
    std::size_t running_runs = 0;
    std::error_code ec;
    for (auto e = fs::recursive_directory_iterator(staging, ec); !ec && e != fs::recursive_directory_iterator();
         e.increment(ec)) {
      if (e->path().filename().string().find(".staging.") != std::string::npos) ++running_runs;
    }
    return running_runs >= 3;
  }));
  const auto r = stop_with(running, GetParam());
  EXPECT_EQ(r.exit_code, expected_exit()) << r.err;
  const auto doc = parse_json(slurp(out + "/compare.json"));
  EXPECT_EQ(doc["status"], "interrupted");
  std::vector<std::string> listed;
  for (const auto& run : doc["runs"]) {
    for (const auto& seed : run["seeds"]) listed.push_back(seed["dir"].get<std::string>());
  }
  std::vector<std::string> present;
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    const bool run_folder = e.is_directory() && (fs::exists(e.path() / "summary.json") ||
                                                 fs::exists(e.path() / "trajectory.csv") ||
                                                 fs::exists(e.path() / "scenario.toml"));
    if (run_folder) present.push_back(fs::relative(e.path(), out).string());
    if (e.is_directory()) {
      EXPECT_FALSE(fs::is_empty(e.path())) << e.path() << " is left empty";
    }
  }
  std::sort(listed.begin(), listed.end());
  std::sort(present.begin(), present.end());
  EXPECT_FALSE(listed.empty());
  EXPECT_EQ(present, listed);
  expect_no_temporaries(out);
}

// A compare over an earlier one, SIGKILLed once its new runs exist: the
// folder still holds the earlier compare whole (its compare.json and every
// run of 0.5 s), and the next compare clears the killed one's staging folder.
TEST(Kill, ACompareKilledOverAnEarlierOneLeavesTheEarlierWhole) {
  const std::string root = fresh_dir("kill_compare");
  const std::string out = root + "/c";
  const auto compare = [&](const char* duration) {
    return std::vector<std::string>{"compare", testing::kPaperScenario, "--plants", "paper,exact", "--set",
                                    std::string("sim.duration=") + duration, "--out", out};
  };
  ASSERT_EQ(run_cli(compare("0.5")).exit_code, 0);
  const auto running = testing::start_cli(compare("300"), "kill_compare");
  // The new compare's first run is under way in its staging folder.
  const auto staged_run = [&] {
    for (const auto& e : fs::directory_iterator(root)) {
      if (e.path().filename().string().rfind(".c.staging.", 0) == 0 && fs::exists(e.path() / "compare.json")) return true;
      if (e.path().filename().string().rfind(".c.staging.", 0) == 0) {
        for (const auto& run : fs::directory_iterator(e.path())) {
          if (run.path().filename().string().find(".staging.") != std::string::npos) return true;
        }
      }
    }
    return false;
  };
  ASSERT_TRUE(wait_until(staged_run));
  kill(running.pid, SIGKILL);
  EXPECT_EQ(testing::wait_cli(running).exit_code, 128 + SIGKILL);
  const auto doc = parse_json(slurp(out + "/compare.json"));
  ASSERT_EQ(doc["runs"].size(), 4u);
  for (const char* run : {"aftsmc-do-paper", "aftsmc-do-exact", "afotvsmc-paper", "afotvsmc-exact"}) {
    // 0.5 s at 1 ms: 501 rows and the header.
    EXPECT_EQ(line_count(slurp(out + "/" + run + "/trajectory.csv")), 502) << run;
  }
  EXPECT_TRUE(fs::exists(out + "/report.md"));
  ASSERT_EQ(run_cli(compare("0.5")).exit_code, 0);
  expect_no_temporaries(root);
}

// An audit over an earlier one, SIGKILLed while its runs are under way in
// its staging folder: the folder still holds the earlier audit byte for byte
// (audit.json, audit.md, its marker), and the next audit clears the killed
// one's staging folder.
TEST(Kill, AnAuditKilledOverAnEarlierOneLeavesTheEarlierWhole) {
  const std::string root = fresh_dir("kill_audit");
  const std::string out = root + "/a";
  const auto audit = [&](const char* duration) {
    return std::vector<std::string>{"audit", testing::kPaperScenario, "--plants", "exact", "--jobs", "1", "--set",
                                    std::string("sim.duration=") + duration, "--out", out};
  };
  ASSERT_EQ(run_cli(audit("0.2")).exit_code, 0);
  std::vector<std::pair<std::string, std::string>> earlier;
  for (const auto& e : fs::directory_iterator(out)) earlier.emplace_back(e.path().filename().string(), slurp(e.path().string()));
  std::sort(earlier.begin(), earlier.end());
  ASSERT_EQ(earlier.size(), 3u);  // .cartpole-output, audit.json, audit.md
  const auto running = testing::start_cli(audit("300"), "kill_audit");
  // The new audit is under way in its staging folder (its marker written).
  ASSERT_TRUE(wait_until([&] {
    const std::string staging = staging_of(out);
    return !staging.empty() && fs::exists(staging + "/.cartpole-output");
  }));
  kill(running.pid, SIGKILL);
  EXPECT_EQ(testing::wait_cli(running).exit_code, 128 + SIGKILL);
  std::vector<std::pair<std::string, std::string>> after;
  for (const auto& e : fs::directory_iterator(out)) after.emplace_back(e.path().filename().string(), slurp(e.path().string()));
  std::sort(after.begin(), after.end());
  EXPECT_EQ(after, earlier);
  ASSERT_EQ(run_cli(audit("0.2")).exit_code, 0);
  expect_no_temporaries(root);
}

INSTANTIATE_TEST_SUITE_P(IntAndTerm, Interrupt, ::testing::Values(SIGINT, SIGTERM));

}  // namespace
}  // namespace cartpole
