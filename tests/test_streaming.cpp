// Streaming rollouts (RolloutOptions::sink) and decimated logging (log.every):
// the streamed bytes equal the in-memory CSV, metrics do not depend on how
// rows are kept, and memory does not grow with the duration.
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "cartpole/app/builtin_registry.h"
#include "cartpole/app/plants.h"
#include "cartpole/app/run_scenario.h"
#include "cartpole/app/compare.h"
#include "cartpole/base/atomic_file.h"
#include "cartpole/base/errors.h"
#include "cartpole/sim/trajectory_csv_file.h"
#include "cartpole/sim/trajectory_csv_reader.h"

namespace cartpole {
namespace {

const std::string kPaper = std::string(CARTPOLE_ASSET_DIR) + "/scenarios/paper.toml";

// Collects what a sink is given, as CSV, and the largest block.
class CsvCapture final : public TrajectorySink {
 public:
  void write(const Trajectory& block, std::size_t count) override {
    if (text.empty()) append_csv_header(block, text);
    append_csv_rows(block, 0, count, text);
    largest_block = std::max(largest_block, count);
    ++calls;
  }
  std::string text;
  std::size_t largest_block = 0;
  std::size_t calls = 0;
};

Scenario paper(double duration, const std::string& plant = "paper") {
  Scenario s = load_builtin_scenario(kPaper);
  s.select_plant(plant);
  s.sim.duration = duration;
  return s;
}

RolloutResult rollout(const Scenario& s, const RolloutOptions& options) {
  const RunPlan plan = compile(s, "paper.toml");
  const std::unique_ptr<Plant> plant = make_plant(plan);
  const std::unique_ptr<Controller> controller = make_controller(plan);
  return run_rollout(plan, *plant, *controller, options);
}

void expect_same_metrics(const Metrics& a, const Metrics& b) {
  EXPECT_EQ(a.iae, b.iae);
  EXPECT_EQ(a.ise, b.ise);
  EXPECT_EQ(a.u_energy, b.u_energy);
  EXPECT_EQ(a.u_total_variation, b.u_total_variation);
  EXPECT_EQ(a.settling_time, b.settling_time);
  EXPECT_EQ(a.rms_e1_tail, b.rms_e1_tail);
  EXPECT_EQ(a.lumped_delta_rms_error, b.lumped_delta_rms_error);
  EXPECT_EQ(a.horizon, b.horizon);
}

TEST(Streaming, StreamedRowsAreTheInMemoryCsvByteForByte) {
  for (const std::string plant : {"paper", "bullet"}) {
    const Scenario s = paper(1.0, plant);
    const RolloutResult whole = rollout(s, {});
    std::string expected;
    write_trajectory_csv(whole.trajectory, expected);
    CsvCapture capture;
    RolloutOptions options;
    options.sink = &capture;
    options.block_rows = 7;  // many flushes, one of them partial
    const RolloutResult streamed = rollout(s, options);
    EXPECT_EQ(capture.text, expected) << plant;
    EXPECT_EQ(streamed.trajectory.rows(), 0u);
    EXPECT_EQ(streamed.samples, whole.trajectory.rows());
    EXPECT_LE(capture.largest_block, 7u);
    expect_same_metrics(streamed.metrics, whole.metrics);
    // The in-memory metrics are compute_metrics of the whole trajectory.
    expect_same_metrics(whole.metrics, compute_metrics(whole.trajectory, s.sim.duration, s.metrics.settle_band));
  }
}

TEST(Streaming, LogEveryKeepsEveryNthRowAndTheLastWithFullRateMetrics) {
  Scenario s = paper(1.0);
  const RolloutResult full = rollout(s, {});
  s.log.every = 30;  // 1000 periods: rows 0, 30, ..., 990 and the last, t = 1
  const RolloutResult decimated = run_scenario(s).result;
  const Trajectory& tr = decimated.trajectory;
  ASSERT_EQ(tr.rows(), 35u);
  for (std::size_t r = 0; r + 1 < tr.rows(); ++r) {
    EXPECT_EQ(tr.get(r, Column::kT), full.trajectory.get(30 * r, Column::kT));
    EXPECT_EQ(tr.get(r, Column::kTheta), full.trajectory.get(30 * r, Column::kTheta));
    EXPECT_EQ(tr.get(r, Column::kDeltaLumped), full.trajectory.get(30 * r, Column::kDeltaLumped));
  }
  EXPECT_EQ(tr.get(34, Column::kT), full.trajectory.get(1000, Column::kT));
  expect_same_metrics(decimated.metrics, full.metrics);
  s.log.every = 0;
  EXPECT_THROW(validate_scenario(s, "s"), InputError);
}

TEST(Streaming, ACsvFileFedOneLargeBlockIsTheInMemoryCsvByteForByte) {
  // 2001 rows in one write(): the file formats and writes them a few
  // hundred rows at a time, and the pieces join up exactly.
  const RolloutResult whole = rollout(paper(2.0), {});
  ASSERT_EQ(whole.trajectory.rows(), 2001u);
  std::string expected;
  write_trajectory_csv(whole.trajectory, expected);
  const std::string path = ::testing::TempDir() + "/streaming_one_block.csv";
  TrajectoryCsvFile csv(path);
  csv.write(whole.trajectory, whole.trajectory.rows());
  csv.commit();
  EXPECT_EQ(read_file(path, kMaxDataInputBytes), expected);

  // No rows at all: the header alone.
  TrajectoryCsvFile empty(path);
  empty.write(whole.trajectory, 0);
  empty.commit();
  EXPECT_EQ(read_file(path, kMaxDataInputBytes), expected.substr(0, expected.find('\n') + 1));
}

long peak_rss_kib() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmHWM:", 0) == 0) return std::stol(line.substr(6));
  }
  return -1;
}

TEST(Streaming, PeakMemoryDoesNotGrowWithATenfoldDuration) {
  const std::string path = ::testing::TempDir() + "/streaming_memory.csv";
  const auto streamed_run = [&](double duration) {
    TrajectoryCsvFile csv(path);
    const RunOutcome out = run_scenario(paper(duration), nullptr, &csv);
    csv.commit();
    return out.result.samples;
  };
  streamed_run(10.0);
  const long after_short = peak_rss_kib();
  const std::size_t rows = streamed_run(100.0);
  const long after_long = peak_rss_kib();
  ASSERT_GT(after_short, 0);
  // Held in memory, the long run's rows alone would take rows x columns x 8
  // bytes (about 19 MiB); streamed, the peak grows by less than 8 MiB.
  const double in_memory_mib = static_cast<double>(rows) * 24.0 * 8.0 / 1048576.0;
  EXPECT_GT(in_memory_mib, 16.0);
  EXPECT_LT(after_long - after_short, 8 * 1024) << "peak " << after_short << " -> " << after_long << " KiB";
  std::ifstream file(path);
  std::size_t lines = 0;
  for (std::string line; std::getline(file, line);) ++lines;
  EXPECT_EQ(lines, rows + 1);  // the header and every row
}

// Every block a reader gives, back as CSV text.
std::string read_back(const std::string& path, std::size_t block_rows, std::size_t* blocks = nullptr) {
  TrajectoryCsvReader reader(path);
  Trajectory block = reader.make_block();
  std::string text;
  append_csv_header(block, text);
  std::size_t calls = 0;
  while (const std::size_t n = reader.read(block, block_rows)) {
    EXPECT_LE(n, block_rows);
    append_csv_rows(block, 0, n, text);
    ++calls;
  }
  if (blocks != nullptr) *blocks = calls;
  return text;
}

TEST(Streaming, ReaderBlocksAreTheFileByteForByte) {
  // A 10 s run's file is ~3 MB: its lines cross the reader's 1 MiB reads.
  const std::string path = ::testing::TempDir() + "/streaming_reader.csv";
  TrajectoryCsvFile csv(path);
  const RunOutcome out = run_scenario(paper(10.0, "exact"), nullptr, &csv);
  csv.commit();
  const std::string file = read_file(path, kMaxDataInputBytes);
  ASSERT_GT(file.size(), std::size_t{2} << 20);
  std::size_t blocks = 0;
  EXPECT_EQ(read_back(path, 4096, &blocks), file);
  EXPECT_EQ(blocks, (out.result.samples + 4095) / 4096);
  EXPECT_EQ(read_back(path, 7), file);  // a block size that does not divide the rows
}

TEST(Streaming, ReaderRefusesADamagedFileWithTheWholeFileReadersMessage) {
  const std::string path = ::testing::TempDir() + "/streaming_damaged.csv";
  const std::vector<std::string> damaged = {
      "t,theta\n0,1\n0.1,2",           // truncated last line
      "t,theta\n0,1\n0.1\n",          // a short row
      "t,theta\n0,1\n0.1,2,3\n",      // a long row
      "t,theta\n0,1\n0.1,abc\n",      // not a number
      "theta\n1\n",                   // no time column
      "",                              // empty
  };
  for (const std::string& text : damaged) {
    write_file_atomically(path, text);
    std::string whole, streamed;
    try {
      (void)parse_trajectory_csv(text, path);
    } catch (const InputError& e) {
      whole = e.what();
    }
    try {
      (void)read_back(path, 1);
    } catch (const InputError& e) {
      streamed = e.what();
    }
    EXPECT_FALSE(whole.empty()) << text;
    EXPECT_EQ(streamed, whole) << text;
  }
  EXPECT_THROW(TrajectoryCsvReader(::testing::TempDir()), InputError);  // a folder
}

TEST(Streaming, CompareMemoryDoesNotGrowWithATenfoldDuration) {
  const std::string out = ::testing::TempDir() + "/streaming_compare";
  const auto compare = [&](double duration) {
    CompareSpec spec;
    spec.scenario_path = kPaper;
    Scenario scenario = load_builtin_scenario(kPaper);
    scenario.sim.duration = duration;
    spec.base = compile(scenario, kPaper);
    spec.controllers = {CompareController("aftsmc-do")};
    spec.plants = {"paper", "exact"};
    spec.out_dir = out;
    return run_compare(spec);
  };
  const CompareResult short_run = compare(6.0);
  const long after_short = peak_rss_kib();
  const CompareResult long_run = compare(60.0);
  const long after_long = peak_rss_kib();
  ASSERT_EQ(long_run.runs.size(), 2u);
  const std::size_t rows = long_run.runs[0].result.samples + long_run.runs[1].result.samples;
  // Held in memory, the two runs' rows would take ~22 MiB; streamed (and the
  // divergence read back a block at a time) the peak grows by < 8 MiB.
  EXPECT_GT(static_cast<double>(rows) * 24.0 * 8.0 / 1048576.0, 20.0);
  EXPECT_EQ(long_run.runs[0].result.trajectory.rows(), 0u);
#if !defined(__SANITIZE_ADDRESS__)
  // (Not under ASan: its quarantine keeps freed memory resident, so there
  // the peak grows with what each compare allocates and frees, ~10 MiB.)
  EXPECT_LT(after_long - after_short, 8 * 1024) << "peak " << after_short << " -> " << after_long << " KiB";
#endif
  // The divergence read from the files is the one of the trajectories in memory.
  const Trajectory a = read_trajectory_csv(out + "/aftsmc-do-paper/trajectory.csv");
  const Trajectory b = read_trajectory_csv(out + "/aftsmc-do-exact/trajectory.csv");
  double worst = 0.0;
  for (std::size_t k = 0; k < std::min(a.rows(), b.rows()); ++k) {
    worst = std::max(worst, std::abs(a.get(k, Column::kTheta) - b.get(k, Column::kTheta)));
  }
  EXPECT_GT(worst, 0.0);
  ASSERT_EQ(long_run.divergence.size(), 1u);
  EXPECT_EQ(long_run.divergence[0].max_abs_theta_diff, worst);
  EXPECT_FALSE(long_run.divergence[0].max_abs_x_diff.has_value());  // the paper plant has no cart
  (void)short_run;
}

}  // namespace
}  // namespace cartpole
