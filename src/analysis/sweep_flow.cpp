#include "cartpole/analysis/sweep_flow.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <thread>
#include <vector>

#include "cartpole/analysis/parallel.h"
#include "cartpole/analysis/plot.h"
#include "cartpole/analysis/progress.h"
#include "cartpole/analysis/sweep_journal.h"
#include "cartpole/analysis/sweep_plots.h"
#include "cartpole/base/errors.h"
#include "cartpole/base/output_debris.h"
#include "cartpole/base/output_folder.h"
#include "cartpole/base/staged_dir.h"

namespace cartpole::analysis {

namespace fs = std::filesystem;

namespace {

void say(const std::function<void(const std::string&)>& to, const std::string& text) {
  if (to) to(text);
}

std::string printed(const char* format, auto... values) {
  std::string line(static_cast<std::size_t>(std::snprintf(nullptr, 0, format, values...)), '\0');
  std::snprintf(line.data(), line.size() + 1, format, values...);
  return line;
}

void remove_file(const std::string& path) {
  std::error_code ec;
  fs::remove(path, ec);
}

std::string default_folder(const SweepPlan& plan, const std::optional<Shard>& shard) {
  std::string base = "renders/" + fs::path(plan.scenario_path).stem().string() + "/sweep";
  if (shard) base += "-shard-" + std::to_string(shard->k) + "-of-" + std::to_string(shard->n);
  return base;
}

// The shard's rollouts that `done` (ascending index) does not hold.
std::vector<std::size_t> rollouts_to_run(const SweepPlan& plan, const Shard& shard, const std::vector<SweepRow>& done) {
  std::vector<std::size_t> todo;
  std::size_t d = 0;
  for (std::size_t i : shard_indices(plan.rollouts(), shard)) {
    while (d < done.size() && done[d].index < i) ++d;
    if (d < done.size() && done[d].index == i) continue;
    todo.push_back(i);
  }
  return todo;
}

}  // namespace

void check_metric_list(const std::string& metric) {
  for (std::size_t at = 0; at <= metric.size();) {
    const std::size_t comma = std::min(metric.find(',', at), metric.size());
    if (comma > at) (void)metric_index(metric_names(), metric.substr(at, comma - at));
    at = comma + 1;
  }
}

const char* to_string(SweepEnd end) {
  switch (end) {
    case SweepEnd::kFinished: return "finished";
    case SweepEnd::kInterrupted: return "interrupted";
    case SweepEnd::kAlreadyComplete: return "complete";
  }
  return "finished";
}

void draw_sweep_plots(const std::string& dir, const std::string& shown_as, const SweepTable& table,
                      const std::string& metric, const SweepMessages& messages) {
  SweepPlotsResult plots;
  try {
    plots = write_sweep_plots(dir, table, metric);
  } catch (const InputError&) {
    throw;
  } catch (const std::runtime_error& e) {
    say(messages.err, std::string("warning: plots not drawn: ") + e.what() + "\n");
    return;
  }
  if (plots.gnuplot_missing && !plots.drawn.empty()) say(messages.err, "note: " + Gnuplot::missing_message() + "\n");
  if (!plots.drawn.empty()) {
    say(messages.out, "plots: " + shown_as + "/plots (" + std::to_string(plots.drawn.size()) + " figure" +
                          (plots.drawn.size() == 1 ? "" : "s") + ")\n");
  }
}

namespace {

// The rows an earlier, interrupted sweep into `out` finished, from its
// pending folder `work`, after checking that it is this sweep (--resume);
// nullopt when there is nothing left to resume. Without --resume an
// interrupted sweep there is refused. Throws InputError.
std::optional<JournalContents> resumed_rows(const std::string& out, const std::string& work, const SweepTable& table,
                                            const SweepRunOptions& o) {
  if (!fs::exists(work) && fs::exists(out + "/" + kSweepPendingFile)) {
    // Interrupted by a build that kept the journal in the folder itself, where nothing of the
    // earlier sweep stayed but its plots: the folder becomes the pending folder.
    fs::rename(out, work);
    fs::remove_all(work + "/plots");
    fs::create_directories(out);
    write_output_marker(out, "sweep");
  }
  const bool has_pending = fs::exists(work + "/" + kSweepPendingFile);
  if (!o.resume) {
    if (has_pending) {
      throw InputError("--out " + out + " holds an interrupted sweep (in " + work +
                       "): add --resume (same arguments) to finish it, or choose another folder");
    }
    return JournalContents{};
  }
  if (!has_pending) {
    // Killed between finishing the sweep and swapping it in: swap it in now.
    if (fs::exists(work + "/sweep.json") && read_sweep_dir(work).sweep == table.sweep) {
      swap_into_place(work, out, "--out");
    }
    if (fs::exists(out + "/sweep.json") && read_sweep_dir(out).sweep == table.sweep) return std::nullopt;
    throw InputError("--resume: " + out + " holds no interrupted sweep (no " + kSweepPendingFile + " in " + work + ")");
  }
  if (const std::string differs = pending_sweep_difference(work, table.sweep, o.shard); !differs.empty()) {
    throw InputError("--resume: the arguments differ from those of the interrupted sweep in " + out + " (" + differs +
                     "); give the same arguments, or drop --resume and choose another --out");
  }
  return read_sweep_journal(work, table.columns());
}

// A new sweep's pending folder `work`, beside `out`, which keeps what it
// holds; a new `out` is made (marked, empty) so that its name is taken.
void start_pending(const std::string& out, const std::string& work, const SweepTable& table) {
  std::error_code ec;
  fs::remove_all(work, ec);  // a sweep killed before it wrote sweep.pending.json
  fs::create_directories(work);
  write_output_marker(work, "sweep");
  write_sweep_pending(work, table.sweep, table.shard);  // also proves the folder writable
  if (!fs::exists(out)) {
    fs::create_directories(out);
    write_output_marker(out, "sweep");
  }
}

}  // namespace

SweepRunResult run_sweep_into(const SweepPlan& plan, const SweepRunOptions& o, const std::atomic<bool>* stop) {
  const SweepMessages& messages = o.messages;
  SweepRunResult result;
  result.jobs = o.jobs > 0 ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  OutputFolder folder = claim_output_folder({o.out, default_folder(plan, o.shard), "sweep", "--out", o.resume});
  const std::string& out = folder.path;
  result.out = out;
  const std::string work = pending_sweep_folder(out);
  remove_stale_debris(work);  // held now: what killed writers left there is nobody's

  SweepTable& table = result.table;
  table.sweep = describe_sweep(plan);
  table.shard = o.shard;
  std::optional<JournalContents> done = resumed_rows(out, work, table, o);
  if (!done) {
    say(messages.out, "nothing to resume: the sweep in " + out + " is complete\n");
    result.end = SweepEnd::kAlreadyComplete;
    return result;
  }
  const std::vector<std::size_t> todo = rollouts_to_run(plan, o.shard.value_or(Shard{}), done->rows);
  // Before anything is written: a rollout that breaks a rule between keys refuses the sweep.
  check_rollouts(plan, todo);
  if (!o.resume) start_pending(out, work, table);
  if (done->dropped_torn_line) say(messages.err, "note: dropped a torn last line of " + work + "/" + kSweepJournalFile + "\n");
  result.done_before = done->rows.size();
  result.todo = todo.size();
  if (o.resume) say(messages.out, printed("resuming: %zu rollouts done, %zu to run\n", done->rows.size(), todo.size()));

  SweepJournal journal(work, table.columns());
  std::vector<SweepRow> fresh(todo.size());
  std::vector<char> finished(todo.size(), 0);
  ProgressLine progress("sweep", todo.size());
  const auto start = std::chrono::steady_clock::now();
  run_parallel(
      todo.size(), result.jobs,
      [&](std::size_t slot) {
        if (stop != nullptr && stop->load()) return;
        SweepRow row = run_sweep_rollout(plan, todo[slot], stop);
        if (row.status == "interrupted") return;
        journal.append(row);
        fresh[slot] = std::move(row);
        finished[slot] = 1;
      },
      progress);
  journal.sync();
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.ran = static_cast<std::size_t>(std::count(finished.begin(), finished.end(), 1));
  if (stop != nullptr && stop->load()) {
    say(messages.out, printed("interrupted: %zu of %zu rollouts finished, kept in %s/%s; resume with the same "
                              "arguments and --resume\n",
                              done->rows.size() + result.ran, done->rows.size() + todo.size(), work.c_str(),
                              kSweepJournalFile));
    result.end = SweepEnd::kInterrupted;
    return result;
  }
  table.rows = std::move(done->rows);
  for (SweepRow& row : fresh) table.rows.push_back(std::move(row));
  std::sort(table.rows.begin(), table.rows.end(), [](const SweepRow& a, const SweepRow& b) { return a.index < b.index; });
  write_sweep_outputs(work, table);

  say(messages.out, sweep_summary_text(table));
  const std::string shard_text = o.shard ? " shard " + std::to_string(o.shard->k) + "/" + std::to_string(o.shard->n) : "";
  say(messages.out, printed("%zu rollouts in %.2f s (%.1f rollouts/s, %u jobs)%s -> %s\n", todo.size(), result.seconds,
                            result.seconds > 0 ? static_cast<double>(todo.size()) / result.seconds : 0.0, result.jobs,
                            shard_text.c_str(), out.c_str()));
  if (o.plots && !o.shard) draw_sweep_plots(work, out, table, o.metric, messages);
  // The journal goes last, so that a sweep killed while drawing resumes (with nothing left to run).
  remove_file(work + "/" + kSweepJournalFile);
  remove_file(work + "/" + kSweepPendingFile);
  swap_into_place(work, out, "--out");
  return result;
}

}  // namespace cartpole::analysis
