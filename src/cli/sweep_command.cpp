// cartpole sweep SCENARIO [--controllers A,B] [--plant P] [--set KEY=VALUE]...
//   [--grid KEY=LO:HI:N]... [--random KEY=uniform(LO,HI)|normal(MU,SD)]... [--samples N] [--seed S]
//   [--jobs J] [--shard K/N] [--metric NAME] [--no-plots] [--out DIR]
#include <nlohmann/json.hpp>
#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "cartpole/analysis/plot.h"
#include "cartpole/analysis/progress.h"
#include "cartpole/analysis/sweep.h"
#include "cartpole/analysis/parallel.h"
#include "cartpole/analysis/sweep_io.h"
#include "cartpole/analysis/sweep_journal.h"
#include "cartpole/analysis/sweep_plots.h"
#include "cartpole/analysis/sweep_summary.h"
#include "cartpole/app/json_text.h"
#include "cartpole/base/atomic_file.h"
#include "cartpole/base/errors.h"
#include "cartpole/app/run_output.h"
#include "cartpole/app/builtin_registry.h"
#include "cartpole/base/output_folder.h"
#include "commands.h"

namespace cartpole::cli {

// Draws a sweep folder's plots and says where they are (sweep and merge).
// sweep.csv and sweep.json are on disk by now: a gnuplot failure is a
// warning, not a lost sweep.
void draw_sweep_plots(const std::string& dir, const analysis::SweepTable& table, const std::string& metric) {
  analysis::SweepPlotsResult plots;
  try {
    plots = analysis::write_sweep_plots(dir, table, metric);
  } catch (const InputError&) {
    throw;
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "warning: plots not drawn: %s\n", e.what());
    return;
  }
  if (plots.gnuplot_missing && !plots.drawn.empty()) {
    std::fprintf(stderr, "note: %s\n", analysis::Gnuplot::missing_message().c_str());
  }
  if (!plots.drawn.empty()) std::printf("plots: %s/plots (%zu figure%s)\n", dir.c_str(), plots.drawn.size(), plots.drawn.size() == 1 ? "" : "s");
}

namespace {

std::string describe_shard(const std::optional<analysis::Shard>& shard) {
  return shard ? std::to_string(shard->k) + "/" + std::to_string(shard->n) : std::string("none");
}

// What a pending sweep must match on --resume: everything that decides the
// rows (not --jobs, --metric or --no-plots).
nlohmann::ordered_json sweep_identity(const analysis::SweepPlan& plan, const std::optional<analysis::Shard>& shard) {
  return {{"sweep", analysis::to_json(analysis::describe_sweep(plan))}, {"shard", describe_shard(shard)}};
}

// The first top-level key of "sweep" whose value differs, for the message.
std::string first_difference(const nlohmann::ordered_json& saved, const nlohmann::ordered_json& now) {
  if (saved.value("shard", "") != now.value("shard", "")) return "--shard";
  if (!saved.contains("sweep") || !saved["sweep"].is_object()) return "sweep";
  for (const auto& [key, value] : now["sweep"].items()) {
    if (!saved["sweep"].contains(key) || saved["sweep"][key] != value) return key;
  }
  return "sweep";
}

void remove_file(const std::string& path) {
  std::error_code ec;
  std::filesystem::remove(path, ec);
}

}  // namespace

int sweep_command(const SweepOptions& o, const std::atomic<bool>* stop) {
  // Everything that needs no rollout is checked first: a bad option costs nothing.
  for (std::size_t at = 0; at <= o.metric.size();) {
    const std::size_t comma = std::min(o.metric.find(',', at), o.metric.size());
    if (comma > at) (void)analysis::metric_index(analysis::metric_names(), o.metric.substr(at, comma - at));
    at = comma + 1;
  }
  if (!o.out.empty()) check_output_path(o.out, "--out");
  if (o.samples < 1) throw InputError("--samples " + std::to_string(o.samples) + ": must be an integer >= 1");
  analysis::SweepSpec spec;
  for (const std::string& g : o.grid) spec.grid.push_back(analysis::parse_grid_axis(g));
  for (const std::string& r : o.random) spec.random.push_back(analysis::parse_random_param(r));
  spec.samples = static_cast<std::uint64_t>(o.samples);
  const auto parsed = std::from_chars(o.seed.data(), o.seed.data() + o.seed.size(), spec.seed);
  if (o.seed.empty() || parsed.ec != std::errc() || parsed.ptr != o.seed.data() + o.seed.size()) {
    throw InputError("--seed " + o.seed + ": must be an integer in [0, 18446744073709551615]");
  }
  const analysis::SweepPlan plan = analysis::make_sweep_plan(o.scenario, o.overrides, o.controllers, o.plant, spec);
  const std::optional<analysis::Shard> shard =
      o.shard.empty() ? std::nullopt : std::optional<analysis::Shard>(analysis::parse_shard(o.shard));
  const unsigned jobs = o.jobs > 0 ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  std::string base = "renders/" + std::filesystem::path(o.scenario).stem().string() + "/sweep";
  if (shard) base += "-shard-" + std::to_string(shard->k) + "-of-" + std::to_string(shard->n);
  OutputFolder folder = claim_output_folder({o.out, base, "sweep", "--out", o.resume});
  const std::string& out = folder.path;
  std::filesystem::create_directories(out);

  analysis::SweepTable table;
  table.sweep = analysis::describe_sweep(plan);
  table.shard = shard;
  const nlohmann::ordered_json identity = sweep_identity(plan, shard);
  const std::string pending = out + "/" + analysis::kSweepPendingFile;
  const bool has_pending = std::filesystem::exists(pending);
  if (o.resume) {
    if (!has_pending) {
      if (std::filesystem::exists(out + "/sweep.json") &&
          analysis::read_sweep_dir(out).sweep == table.sweep) {
        std::printf("nothing to resume: the sweep in %s is complete\n", out.c_str());
        return 0;
      }
      throw InputError("--resume: " + out + " holds no interrupted sweep (no " + analysis::kSweepPendingFile + ")");
    }
    nlohmann::ordered_json saved;
    try {
      saved = parse_ordered_json(read_file(pending));
    } catch (const nlohmann::json::exception& e) {
      throw InputError(pending + ": not valid JSON (" + e.what() + ")");
    }
    if (saved != identity) {
      throw InputError("--resume: the arguments differ from those of the interrupted sweep in " + out + " (" +
                       first_difference(saved, identity) + "); give the same arguments, or drop --resume and choose another --out");
    }
  } else if (has_pending) {
    throw InputError("--out " + out + " holds an interrupted sweep: add --resume (same arguments) to finish it, or choose another folder");
  } else {
    // A fresh sweep: nothing of an earlier one may stay beside it.
    for (const char* f : {"sweep.csv", "sweep.json", analysis::kSweepJournalFile}) remove_file(out + "/" + f);
    write_output_marker(out, "sweep");
    write_file_atomically(pending, identity.dump(2) + "\n");  // also proves the folder writable
  }

  analysis::JournalContents done = analysis::read_sweep_journal(out, table.columns());
  if (done.dropped_torn_line) std::fprintf(stderr, "note: dropped a torn last line of %s/%s\n", out.c_str(), analysis::kSweepJournalFile);
  const analysis::Shard slice = shard.value_or(analysis::Shard{});
  std::vector<std::size_t> todo;
  {
    std::size_t d = 0;
    for (std::size_t i : analysis::shard_indices(plan.rollouts(), slice)) {
      while (d < done.rows.size() && done.rows[d].index < i) ++d;
      if (d < done.rows.size() && done.rows[d].index == i) continue;
      todo.push_back(i);
    }
  }
  if (o.resume) std::printf("resuming: %zu rollouts done, %zu to run\n", done.rows.size(), todo.size());

  analysis::SweepJournal journal(out, table.columns());
  std::vector<analysis::SweepRow> fresh(todo.size());
  std::vector<char> finished(todo.size(), 0);
  analysis::ProgressLine progress("sweep", todo.size());
  const auto start = std::chrono::steady_clock::now();
  analysis::run_parallel(
      todo.size(), jobs,
      [&](std::size_t slot) {
        if (stop != nullptr && stop->load()) return;
        analysis::SweepRow row = analysis::run_sweep_rollout(plan, todo[slot], stop);
        if (row.status == "interrupted") return;
        journal.append(row);
        fresh[slot] = std::move(row);
        finished[slot] = 1;
      },
      progress);
  journal.sync();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (stop != nullptr && stop->load()) {
    const std::size_t count = done.rows.size() + static_cast<std::size_t>(std::count(finished.begin(), finished.end(), 1));
    std::printf("interrupted: %zu of %zu rollouts finished, kept in %s/%s; resume with the same arguments and --resume\n",
                count, done.rows.size() + todo.size(), out.c_str(), analysis::kSweepJournalFile);
    return 0;
  }
  table.rows = std::move(done.rows);
  for (analysis::SweepRow& row : fresh) table.rows.push_back(std::move(row));
  std::sort(table.rows.begin(), table.rows.end(),
            [](const analysis::SweepRow& a, const analysis::SweepRow& b) { return a.index < b.index; });
  analysis::write_sweep_outputs(out, table);
  remove_file(out + "/" + analysis::kSweepJournalFile);
  remove_file(pending);

  std::fputs(analysis::sweep_summary_text(table).c_str(), stdout);
  std::printf("%zu rollouts in %.2f s (%.1f rollouts/s, %u jobs)%s -> %s\n", todo.size(), seconds,
              seconds > 0 ? static_cast<double>(todo.size()) / seconds : 0.0, jobs,
              shard ? (" shard " + o.shard).c_str() : "", out.c_str());
  if (!o.no_plots && !shard) draw_sweep_plots(out, table, o.metric);
  return 0;
}

}  // namespace cartpole::cli
