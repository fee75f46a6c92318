// Input files the user can get wrong: only regular files, a size cap, a
// TOML nesting cap, and saved trajectories checked line by line.
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "cli_runner.h"

namespace cartpole {
namespace {

namespace fs = std::filesystem;
using testing::fresh_dir;
using testing::line_count;
using testing::run_cli;
using testing::slurp;

const std::string& kPaper = testing::kPaperScenario;

void expect_error(const testing::CliResult& r, const std::string& needle) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(line_count(r.err), 1) << r.err;
  EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
}

TEST(CliInputs, AStepBulletCannotTakeIsExitTwoNamingTheBoundAndWritesNothing) {
  // The schema allows any sim.dt in (0, 0.1]; Bullet takes no step below
  // DBL_EPSILON (tests/test_bullet_plant.cpp pins that down), so the plant
  // refuses it at the first step, before a row is published.
  const std::string out = fresh_dir("tiny_dt") + "/run";
  expect_error(run_cli({"run", kPaper, "--set", "sim.dt=1e-17", "--set", "sim.control_period=1e-17", "--set",
                        "sim.duration=1e-15", "--out", out}),
               "bullet plant: BulletPlant::step: dt = 1e-17 s; allowed: finite and > 2.2e-16 s");
  EXPECT_FALSE(fs::exists(out));
}

TEST(CliInputs, AFifoAsScenarioIsRefusedWithoutBlocking) {
  const std::string fifo = fresh_dir("fifo") + ".toml";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0644), 0);
  expect_error(run_cli({"run", fifo, "--out", fresh_dir("fifo_out")}), fifo + ": not a regular file");
  fs::remove(fifo);
}

TEST(CliInputs, AnOversizedScenarioIsRefused) {
  const std::string big = fresh_dir("big") + ".toml";
  std::ofstream(big).close();
  fs::resize_file(big, (std::size_t{16} << 20) + 1);  // sparse: costs no disk
  expect_error(run_cli({"run", big, "--out", fresh_dir("big_out")}), "more than the 16 MiB allowed");
  fs::remove(big);
}

TEST(CliInputs, DeeplyNestedTomlIsRefusedBeforeParsing) {
  const std::string deep = fresh_dir("deep") + ".toml";
  std::ofstream(deep) << "x = " << std::string(100000, '[') << std::string(100000, ']') << "\n";
  expect_error(run_cli({"run", deep, "--out", fresh_dir("deep_out")}), deep + ":1: arrays and tables nested deeper than 32");
  // Brackets inside strings and comments do not count.
  const std::string quoted = fresh_dir("quoted") + ".toml";
  std::ofstream(quoted) << "# " << std::string(100, '[') << "\n[sim]\nplant = \"paper\"\n[controller]\nname = \"aftsmc-do\"\n";
  EXPECT_EQ(run_cli({"run", quoted, "--set", "sim.duration=1", "--out", fresh_dir("quoted_out")}).exit_code, 0);
}

// toml++ recursed once per part of a dotted key or header: 35,000 parts were a SIGSEGV.
TEST(CliInputs, DeeplyDottedKeysAndHeadersAreRefusedNotACrash) {
  std::string key = "a";
  for (int i = 1; i < 35000; ++i) key += ".a";
  const std::pair<std::string, std::string> cases[] = {
      {key + " = 1\n", ":1: "}, {"[" + key + "]\n", ":1: "}, {"[sim]\nx = {" + key + " = 1}\n", ":2: "}};
  for (const auto& [text, line] : cases) {
    const std::string deep = fresh_dir("dotted") + ".toml";
    std::ofstream(deep) << text;
    const std::string out = fresh_dir("dotted_out");
    expect_error(run_cli({"run", deep, "--out", out}), deep + line + "arrays and tables nested deeper than 32 levels");
    EXPECT_FALSE(fs::exists(out));
  }
}

// --video without ffmpeg failed after the work: compare ran all its runs and
// drew its figures, render left a folder holding only its marker.
TEST(CliInputs, VideoWithoutFfmpegFailsBeforeAnyWork) {
  const std::string run = fresh_dir("no_ffmpeg_run");
  ASSERT_EQ(run_cli({"run", kPaper, "--set", "sim.duration=0.2", "--out", run}).exit_code, 0);
  const std::string saved = std::getenv("PATH") != nullptr ? std::getenv("PATH") : "";
  ::setenv("PATH", fresh_dir("empty_path").c_str(), 1);  // a PATH without ffmpeg
  const std::string needs = "--video needs the program 'ffmpeg', which is not on PATH";
  const std::string compare = fresh_dir("no_ffmpeg_compare");
  const testing::CliResult c = run_cli({"compare", kPaper, "--set", "sim.duration=0.2", "--video", "--out", compare});
  const std::string ran = fresh_dir("no_ffmpeg_run2");
  const testing::CliResult r = run_cli({"run", kPaper, "--set", "sim.duration=0.2", "--video", "--out", ran});
  const std::string rendered = fresh_dir("no_ffmpeg_render");
  const testing::CliResult v = run_cli({"render", run, "--video", "--out", rendered});
  ::setenv("PATH", saved.c_str(), 1);
  expect_error(c, needs);
  EXPECT_EQ(c.out, "") << "no run before the refusal";
  EXPECT_FALSE(fs::exists(compare));
  expect_error(r, needs);
  EXPECT_FALSE(fs::exists(ran));
  expect_error(v, needs);
  EXPECT_FALSE(fs::exists(rendered));
}

class MalformedTrajectory : public ::testing::Test {
 protected:
  void SetUp() override {
    run_ = fresh_dir("malformed");
    ASSERT_EQ(run_cli({"run", kPaper, "--plant", "paper", "--set", "sim.duration=0.5", "--out", run_}).exit_code, 0);
    csv_ = slurp(run_ + "/trajectory.csv");
    const std::string header = csv_.substr(0, csv_.find('\n'));
    cells_ = static_cast<int>(std::count(header.begin(), header.end(), ',')) + 1;
  }
  void write(const std::string& text) { std::ofstream(run_ + "/trajectory.csv", std::ios::binary) << text; }
  testing::CliResult render() { return run_cli({"render", run_, "--frames", "--width", "64", "--height", "48"}); }
  std::string run_;
  std::string csv_;
  int cells_ = 0;  // of the header
};

TEST_F(MalformedTrajectory, ATruncatedLastLineIsRefusedWithItsNumber) {
  const int lines = line_count(csv_);
  write(csv_.substr(0, csv_.size() - 7));  // the last row loses its end and newline
  expect_error(render(), "trajectory.csv:" + std::to_string(lines) + ": truncated last line");
}

TEST_F(MalformedTrajectory, AShortRowIsRefusedWithItsNumber) {
  const std::size_t third = csv_.find('\n', csv_.find('\n', csv_.find('\n') + 1) + 1);  // end of line 3
  const std::size_t cut = csv_.rfind(',', third);
  write(csv_.substr(0, cut) + csv_.substr(third));
  expect_error(render(), "trajectory.csv:3: " + std::to_string(cells_ - 1) + " cells, the header has " +
                             std::to_string(cells_));
}

TEST_F(MalformedTrajectory, ExtraCellsAreRefusedWithTheirLineNumber) {
  const std::size_t second = csv_.find('\n', csv_.find('\n') + 1);  // end of line 2
  write(csv_.substr(0, second) + ",1" + csv_.substr(second));
  expect_error(render(), "trajectory.csv:2: " + std::to_string(cells_ + 1) + " cells, the header has " +
                             std::to_string(cells_));
}

}  // namespace
}  // namespace cartpole
