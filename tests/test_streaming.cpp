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
#include "cartpole/sim/trajectory_csv_file.h"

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
  resolve_truth(s);
  return s;
}

RolloutResult rollout(const Scenario& s, const RolloutOptions& options) {
  const std::unique_ptr<Plant> plant = make_plant(s);
  const std::unique_ptr<Controller> controller = make_controller(s);
  return run_rollout(s, *plant, *controller, options);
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

}  // namespace
}  // namespace cartpole
