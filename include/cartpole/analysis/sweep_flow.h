#pragma once
// A sweep run into its folder, from a plan (sweep.h) to the files: the
// folder chosen and locked (base/output_folder.h), the shard's rollouts, on
// --resume those the journal has not finished, each checked before the first
// runs, then run on worker threads with each row journalled as it finishes
// in the sweep's pending folder beside its folder (sweep_journal.h), then
// sweep.csv and sweep.json from the rows in index order (sweep_io.h), the
// summary and, unless sharded, the plots (sweep_plots.h), and the pending
// folder swapped whole into the folder's place: the folder holds the earlier
// sweep until the new one is complete, and nothing of the earlier one stays.
// `cartpole sweep` parses its arguments into a plan and these options and
// calls run_sweep_into; Python's sweep() calls the same.

#include <atomic>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>

#include "cartpole/analysis/sweep.h"
#include "cartpole/analysis/sweep_io.h"
#include "cartpole/sim/metric_table.h"

namespace cartpole::analysis {

// Where the sweep's messages go: `out` what it reports (the CLI's stdout),
// `err` notes and warnings (stderr). Each call is one or more whole lines.
struct SweepMessages {
  std::function<void(const std::string&)> out;
  std::function<void(const std::string&)> err;
};

struct SweepRunOptions {
  std::string out;              // the folder; empty: renders/<scenario stem>/sweep[-shard-K-of-N][-n]
  std::optional<Shard> shard;   // the rollouts with index % N == K - 1 only
  unsigned jobs = 0;            // worker threads; 0: one per core
  bool resume = false;          // finish the interrupted sweep in `out` (the newest default folder)
  bool plots = true;            // drawn for an unsharded sweep
  std::string metric = metric_key(MetricId::kSettlingTime);  // of the plots, comma separated
  SweepMessages messages;
};

enum class SweepEnd {
  kFinished,         // every rollout done: sweep.csv and sweep.json written
  kInterrupted,      // stopped: the finished rows are kept in the pending folder's journal for --resume
  kAlreadyComplete,  // --resume over a sweep with nothing left to run
};

// "finished", "interrupted", "complete".
[[nodiscard]] const char* to_string(SweepEnd end);

struct SweepRunResult {
  SweepEnd end = SweepEnd::kFinished;
  std::string out;              // the folder
  SweepTable table;             // kFinished: every row of the sweep (or shard), by index
  std::size_t done_before = 0;  // rows found finished in the journal (--resume)
  std::size_t ran = 0;          // rollouts this call finished
  std::size_t todo = 0;         // rollouts this call had to run
  unsigned jobs = 0;
  double seconds = 0.0;         // wall-clock time of the rollouts
};

// Throws InputError unless every name of the comma-separated `metric` list
// (SweepRunOptions::metric) is a metric of the table: checked before a
// sweep starts, so that a typo costs no rollout.
void check_metric_list(const std::string& metric);

// Runs `plan` into its folder (see above). `stop` set: the workers stop
// after their current rollout and the result is kInterrupted. Throws
// InputError on bad options (a folder of another kind, --resume with other
// arguments or without an interrupted sweep, an interrupted sweep without
// --resume) before any rollout runs.
[[nodiscard]] SweepRunResult run_sweep_into(const SweepPlan& plan, const SweepRunOptions& options,
                                            const std::atomic<bool>* stop);

// Draws the plots of the sweep folder `dir` (a staging folder that becomes
// `shown_as`) and says where they will be (sweep and merge). sweep.csv and
// sweep.json are on disk by then: a gnuplot failure is a warning, not a lost
// sweep. Throws InputError for an unknown metric.
void draw_sweep_plots(const std::string& dir, const std::string& shown_as, const SweepTable& table,
                      const std::string& metric, const SweepMessages& messages);

}  // namespace cartpole::analysis
