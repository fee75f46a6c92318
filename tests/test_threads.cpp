// The code that runs threads, in one small executable that .ci/run also
// builds and runs under ThreadSanitizer: the sweep's worker pool (rollouts
// on several threads, rows appended to the journal from each), the
// fixed-time study's, and the renderer's stdin feeder (AsyncStdinWriter,
// the thread that hands frames to ffmpeg), and BackgroundSink (a run's rows
// formatted and written on a thread of their own), and Gnuplot::draw_all
// (figures drawn by several gnuplot processes at once). Each test also
// checks the result against the same work on one thread.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "async_stdin_writer.h"
#include "cartpole/app/builtin_registry.h"
#include "cartpole/app/plants.h"
#include "cartpole/app/run_scenario.h"
#include "cartpole/analysis/fixed_time_study.h"
#include "cartpole/analysis/parallel.h"
#include "cartpole/analysis/plot.h"
#include "cartpole/analysis/sweep.h"
#include "cartpole/analysis/sweep_io.h"
#include "cartpole/analysis/sweep_journal.h"
#include "cartpole/base/atomic_file.h"
#include "cartpole/render/subprocess.h"
#include "cartpole/sim/background_sink.h"
#include "cartpole/sim/rollout.h"
#include "cartpole/sim/trajectory_csv_file.h"
#include "small_sweep.h"
#include "fresh_dir.h"

namespace cartpole::analysis {
namespace {

namespace fs = std::filesystem;

const std::string kPaper = std::string(CARTPOLE_ASSET_DIR) + "/scenarios/paper.toml";

std::string fresh_dir(const std::string& name) {
  const fs::path dir = ::cartpole::testing::fresh_dir("threads_" + name);
  fs::create_directories(dir);
  return dir.string();
}

SweepPlan small_plan() { return small_sweep_plan("0.5"); }

std::string csv_of(const SweepPlan& plan, std::vector<SweepRow> rows) {
  SweepTable t;
  t.sweep = describe_sweep(plan);
  t.rows = std::move(rows);
  return sweep_csv_text(t);
}

TEST(Threads, SweepResultsDoNotDependOnTheNumberOfThreads) {
  const SweepPlan plan = small_plan();
  ASSERT_EQ(plan.rollouts(), 16u);
  ProgressLine quiet("test", plan.rollouts(), false);
  const std::string one = csv_of(plan, run_sweep(plan, Shard{}, 1, quiet));
  EXPECT_EQ(csv_of(plan, run_sweep(plan, Shard{}, 2, quiet)), one);
  EXPECT_EQ(csv_of(plan, run_sweep(plan, Shard{}, 5, quiet)), one);
  // Rollout i alone gives row i.
  const std::vector<SweepRow> rows = run_sweep(plan, Shard{}, 3, quiet);
  EXPECT_EQ(sweep_csv_line(run_sweep_rollout(plan, 11)), sweep_csv_line(rows[11]));
}

TEST(Threads, JournalAppendedFromEveryWorkerHoldsEachRowOnce) {
  // As `sweep` does: each worker appends its finished row to rollouts.csv.
  const SweepPlan plan = small_plan();
  SweepTable table;
  table.sweep = describe_sweep(plan);
  const std::string dir = fresh_dir("journal");
  {
    SweepJournal journal(dir, table.columns());
    ProgressLine quiet("test", plan.rollouts(), false);
    run_parallel(plan.rollouts(), 4, [&](std::size_t i) { journal.append(run_sweep_rollout(plan, i)); }, quiet);
    journal.sync();
  }
  const JournalContents back = read_sweep_journal(dir, table.columns());
  EXPECT_FALSE(back.dropped_torn_line);
  ASSERT_EQ(back.rows.size(), plan.rollouts());
  ProgressLine quiet("test", plan.rollouts(), false);
  EXPECT_EQ(csv_of(plan, back.rows), csv_of(plan, run_sweep(plan, Shard{}, 1, quiet)));
}

TEST(Threads, FixedTimeStudyDoesNotDependOnTheNumberOfThreads) {
  FixedTimeOptions o;
  o.scenario_path = kPaper;
  o.overrides = {"sim.duration=0.5"};
  o.plant = "paper";
  o.controllers = "aftsmc-do,afotvsmc";
  o.boxes = {{0.1, 0.2}, {0.3, 0.5}};
  o.points = 2;
  ProgressLine quiet("test", 16, false);
  o.jobs = 1;
  const FixedTimeStudy serial = run_fixed_time_study(o, quiet);
  o.jobs = 3;
  const FixedTimeStudy threaded = run_fixed_time_study(o, quiet);
  ASSERT_EQ(serial.runs.size(), 16u);
  ASSERT_EQ(threaded.runs.size(), serial.runs.size());
  for (std::size_t i = 0; i < serial.runs.size(); ++i) {
    EXPECT_EQ(threaded.runs[i].status, serial.runs[i].status) << i;
    EXPECT_EQ(threaded.runs[i].settling_time, serial.runs[i].settling_time) << i;
    EXPECT_EQ(threaded.runs[i].s_time, serial.runs[i].s_time) << i;
    EXPECT_EQ(threaded.runs[i].max_abs_u, serial.runs[i].max_abs_u) << i;
  }
}

TEST(Threads, StdinFeederDeliversEveryBufferInOrder) {
  const std::string out = fresh_dir("feeder") + "/received.bin";
  std::string expected;
  {
    SpawnOptions options;
    options.pipe_stdin = true;
    options.stdout_path = out;
    Subprocess cat({"cat"}, options);
    AsyncStdinWriter writer(cat, 3);
    for (std::size_t frame = 0; frame < 200; ++frame) {
      const std::size_t size = 1000 + 37 * frame;  // buffers of changing sizes, reused
      const auto value = static_cast<std::uint8_t>(frame);
      ASSERT_TRUE(writer.push(size, [&](std::uint8_t* p) { std::fill(p, p + size, value); }));
      expected.append(size, static_cast<char>(value));
    }
    ASSERT_TRUE(writer.drain());
    EXPECT_EQ(cat.wait(), 0);
  }
  EXPECT_EQ(read_file(out, kMaxDataInputBytes), expected);
}

TEST(Threads, StdinFeederStopsWhenTheChildGoesAway) {
  SpawnOptions options;
  options.pipe_stdin = true;
  Subprocess head({"head", "-c", "10"}, options);  // reads 10 bytes, then exits
  AsyncStdinWriter writer(head, 2);
  bool refused = false;
  for (int frame = 0; frame < 2000 && !refused; ++frame) {
    refused = !writer.push(65536, [](std::uint8_t* p) { std::fill(p, p + 65536, std::uint8_t{1}); });
  }
  EXPECT_TRUE(refused || !writer.drain());
  EXPECT_EQ(head.wait(), 0);
}

// A child that never reads: the feeder's thread blocks in its first write
// and push() waits for room. Setting the stop token (from another thread,
// as the signal handler does) makes that push() give up; kill() then ends
// the child, which unblocks the write, so nothing waits for it.
TEST(Threads, StdinFeederGivesUpWaitingOnceStopped) {
  SpawnOptions options;
  options.pipe_stdin = true;
  Subprocess sleeper({"sleep", "30"}, options);
  std::atomic<bool> stop{false};
  {
    AsyncStdinWriter writer(sleeper, 1, &stop);
    constexpr std::size_t kBig = 1 << 20;  // far more than a pipe holds
    ASSERT_TRUE(writer.push(kBig, [](std::uint8_t* p) { std::fill(p, p + kBig, std::uint8_t{7}); }));
    std::thread stopper([&stop] {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      stop.store(true);
    });
    EXPECT_FALSE(writer.push(kBig, [](std::uint8_t* p) { std::fill(p, p + kBig, std::uint8_t{8}); }));
    stopper.join();
    sleeper.kill();
  }
  // Without the token push() waits until the child's 30 s are over and it
  // exits by itself (0): the kill that ends it shows push() gave up first.
  EXPECT_EQ(sleeper.wait(), 128 + SIGKILL);
}

// A 1 s paper-plant rollout, streamed to `sink` in blocks of `block_rows`
// when a sink is given.
RolloutResult paper_rollout(TrajectorySink* sink, std::size_t block_rows) {
  Scenario s = default_scenario();
  s.sim.duration = 1.0;
  const RunPlan plan = compile(s, "defaults");
  const auto plant = make_plant(plan);
  const auto controller = make_controller(plan);
  RolloutOptions options;
  options.sink = sink;
  options.block_rows = block_rows;
  return run_rollout(plan, *plant, *controller, options);
}

TEST(Threads, BackgroundSinkWritesTheInMemoryCsvByteForByte) {
  std::string expected;
  write_trajectory_csv(paper_rollout(nullptr, 1).trajectory, expected);
  const std::string path = fresh_dir("background_sink") + "/trajectory.csv";
  TrajectoryCsvFile csv(path);
  {
    BackgroundSink background(csv);
    paper_rollout(&background, 7);  // 143 hand-overs, the last one partial
    background.finish();
  }
  csv.commit();
  EXPECT_EQ(read_file(path, kMaxDataInputBytes), expected);
}

// Fails on its third block, as a full disk would.
class FailingSink final : public TrajectorySink {
 public:
  void write(const Trajectory&, std::size_t) override {
    if (++blocks == 3) throw std::runtime_error("disk full at block 3");
  }
  int blocks = 0;
};

TEST(Threads, BackgroundSinkPassesOnTheInnerSinksError) {
  FailingSink failing;
  try {
    BackgroundSink background(failing);
    paper_rollout(&background, 50);
    background.finish();
    FAIL() << "the error was swallowed";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "disk full at block 3");
  }
  EXPECT_EQ(failing.blocks, 3);  // nothing is written after the failed block
}

// An inner sink whose writes wait at a gate the test opens, counting the
// writes begun and finished.
class GatedSink final : public TrajectorySink {
 public:
  void write(const Trajectory&, std::size_t count) override {
    std::unique_lock lock(mutex_);
    ++begun_;
    rows_ += count;
    changed_.notify_all();
    changed_.wait(lock, [&] { return open_; });
    ++finished_;
  }
  void wait_until_begun(int writes) {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return begun_ >= writes; });
  }
  void open() {
    const std::lock_guard lock(mutex_);
    open_ = true;
    changed_.notify_all();
  }
  [[nodiscard]] int begun() {
    const std::lock_guard lock(mutex_);
    return begun_;
  }
  [[nodiscard]] int finished() {
    const std::lock_guard lock(mutex_);
    return finished_;
  }
  [[nodiscard]] std::size_t rows() {
    const std::lock_guard lock(mutex_);
    return rows_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  bool open_ = false;
  int begun_ = 0;
  int finished_ = 0;
  std::size_t rows_ = 0;
};

TEST(Threads, BackgroundSinkDroppedMidRunStopsItsThread) {
  // The worker is inside the inner sink's write of block 1 and block 2
  // waits when the sink is dropped without finish(): the destructor joins
  // the worker, so once it returns no write is still running, and nothing
  // more is written after it.
  GatedSink inner;
  auto background = std::make_unique<BackgroundSink>(inner);
  Trajectory block;
  block.add_row();
  background->write(block, 1);
  inner.wait_until_begun(1);
  background->write(block, 1);
  std::atomic<bool> dropping{false};
  std::thread opener([&] {
    while (!dropping.load()) std::this_thread::yield();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));  // lets the destructor start waiting
    inner.open();
  });
  dropping = true;
  background.reset();
  EXPECT_EQ(inner.begun(), inner.finished());  // joined, not detached
  const int written = inner.begun();
  EXPECT_GE(written, 1);
  EXPECT_LE(written, 2);  // block 2 dropped, or taken before the stop
  EXPECT_EQ(inner.rows(), static_cast<std::size_t>(written));
  opener.join();
  EXPECT_EQ(inner.begun(), written);
}

TEST(Threads, DrawAllGivesTheSameFiguresOnThreeThreadsAsOnOne) {
  const Gnuplot gnuplot;
  if (!gnuplot.available()) GTEST_SKIP() << "gnuplot is not installed";
  const std::string one = fresh_dir("draw_one"), three = fresh_dir("draw_three");
  std::string csv = "t,y\n";
  for (int k = 0; k <= 50; ++k) csv += std::to_string(k) + "," + std::to_string(k * k % 17) + "\n";
  std::vector<Figure> figures(6);
  for (std::size_t i = 0; i < figures.size(); ++i) {
    figures[i].name = "f" + std::to_string(i);
    figures[i].panels.push_back({"", "t", "y", {}, {{"data.csv", "1:2", "y", "lines"}}});
  }
  for (const std::string& dir : {one, three}) write_file_atomically(dir + "/data.csv", csv);
  const std::vector<DrawOutcome> serial = gnuplot.draw_all(one, figures, 1);
  const std::vector<DrawOutcome> parallel = gnuplot.draw_all(three, figures, 3);
  ASSERT_EQ(parallel.size(), serial.size());
  for (std::size_t i = 0; i < figures.size(); ++i) {
    EXPECT_EQ(parallel[i].error, "");
    EXPECT_TRUE(parallel[i].result.rendered);
    EXPECT_EQ(fs::path(parallel[i].result.png).filename(), fs::path(serial[i].result.png).filename());
    EXPECT_EQ(fs::file_size(parallel[i].result.png), fs::file_size(serial[i].result.png));
  }
}

}  // namespace
}  // namespace cartpole::analysis
