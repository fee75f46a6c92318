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
#include "cartpole/base/output_folder.h"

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

void draw_sweep_plots(const std::string& dir, const SweepTable& table, const std::string& metric,
                      const SweepMessages& messages) {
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
    say(messages.out, "plots: " + dir + "/plots (" + std::to_string(plots.drawn.size()) + " figure" +
                          (plots.drawn.size() == 1 ? "" : "s") + ")\n");
  }
}

SweepRunResult run_sweep_into(const SweepPlan& plan, const SweepRunOptions& o, const std::atomic<bool>* stop) {
  const SweepMessages& messages = o.messages;
  SweepRunResult result;
  result.jobs = o.jobs > 0 ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  OutputFolder folder = claim_output_folder({o.out, default_folder(plan, o.shard), "sweep", "--out", o.resume});
  const std::string& out = folder.path;
  result.out = out;

  SweepTable& table = result.table;
  table.sweep = describe_sweep(plan);
  table.shard = o.shard;
  const bool has_pending = fs::exists(out + "/" + kSweepPendingFile);
  JournalContents done;
  if (o.resume) {
    if (!has_pending) {
      if (fs::exists(out + "/sweep.json") && read_sweep_dir(out).sweep == table.sweep) {
        say(messages.out, "nothing to resume: the sweep in " + out + " is complete\n");
        result.end = SweepEnd::kAlreadyComplete;
        return result;
      }
      throw InputError("--resume: " + out + " holds no interrupted sweep (no " + kSweepPendingFile + ")");
    }
    if (const std::string differs = pending_sweep_difference(out, table.sweep, o.shard); !differs.empty()) {
      throw InputError("--resume: the arguments differ from those of the interrupted sweep in " + out + " (" +
                       differs + "); give the same arguments, or drop --resume and choose another --out");
    }
    done = read_sweep_journal(out, table.columns());
  } else if (has_pending) {
    throw InputError("--out " + out + " holds an interrupted sweep: add --resume (same arguments) to finish it, or choose another folder");
  }
  const std::vector<std::size_t> todo = rollouts_to_run(plan, o.shard.value_or(Shard{}), done.rows);
  // Before anything is written: a rollout that breaks a rule between keys refuses the sweep.
  check_rollouts(plan, todo);
  if (!o.resume) {
    // A fresh sweep: nothing of an earlier one may stay beside it.
    fs::create_directories(out);
    for (const char* f : {"sweep.csv", "sweep.json", kSweepJournalFile}) remove_file(out + "/" + f);
    write_output_marker(out, "sweep");
    write_sweep_pending(out, table.sweep, o.shard);  // also proves the folder writable
  }
  if (done.dropped_torn_line) say(messages.err, "note: dropped a torn last line of " + out + "/" + kSweepJournalFile + "\n");
  result.done_before = done.rows.size();
  result.todo = todo.size();
  if (o.resume) say(messages.out, printed("resuming: %zu rollouts done, %zu to run\n", done.rows.size(), todo.size()));

  SweepJournal journal(out, table.columns());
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
                              done.rows.size() + result.ran, done.rows.size() + todo.size(), out.c_str(),
                              kSweepJournalFile));
    result.end = SweepEnd::kInterrupted;
    return result;
  }
  table.rows = std::move(done.rows);
  for (SweepRow& row : fresh) table.rows.push_back(std::move(row));
  std::sort(table.rows.begin(), table.rows.end(), [](const SweepRow& a, const SweepRow& b) { return a.index < b.index; });
  write_sweep_outputs(out, table);
  remove_file(out + "/" + kSweepJournalFile);
  remove_file(out + "/" + kSweepPendingFile);

  say(messages.out, sweep_summary_text(table));
  const std::string shard_text = o.shard ? " shard " + std::to_string(o.shard->k) + "/" + std::to_string(o.shard->n) : "";
  say(messages.out, printed("%zu rollouts in %.2f s (%.1f rollouts/s, %u jobs)%s -> %s\n", todo.size(), result.seconds,
                            result.seconds > 0 ? static_cast<double>(todo.size()) / result.seconds : 0.0, result.jobs,
                            shard_text.c_str(), out.c_str()));
  if (o.plots && !o.shard) draw_sweep_plots(out, table, o.metric, messages);
  return result;
}

}  // namespace cartpole::analysis
