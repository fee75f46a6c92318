// cartpole merge DIR... --out DIR [--metric NAME] [--no-plots]
#include <nlohmann/json.hpp>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "cartpole/analysis/sweep_flow.h"
#include "cartpole/analysis/sweep_io.h"
#include "cartpole/analysis/sweep_row.h"
#include "cartpole/analysis/sweep_summary.h"
#include "cartpole/app/json_text.h"
#include "cartpole/app/run_output.h"
#include "cartpole/base/atomic_file.h"
#include "cartpole/base/errors.h"
#include "cartpole/base/output_folder.h"
#include "cartpole/base/staged_dir.h"
#include "commands.h"

namespace cartpole::cli {


namespace {

namespace fs = std::filesystem;

bool is_shard_folder(const fs::path& dir) {
  std::error_code ec;
  const fs::path json = dir / "sweep.json";
  if (!fs::is_regular_file(json, ec)) return false;
  try {
    return !parse_json(read_file(json.string())).at("shard").is_null();
  } catch (const nlohmann::json::exception&) {
    return false;  // not a sweep.json this build reads: the kind check decides
  }
}

// Writing the merge over a shard (one of its inputs or any other) would lose
// that shard's rows, and writing it inside one would put a sweep in a shard's
// folder: --out and every folder above it are checked.
void refuse_shard_output(const std::string& out, const std::vector<std::string>& dirs) {
  std::error_code ec;
  const fs::path target = fs::weakly_canonical(fs::absolute(out, ec), ec);
  for (fs::path at = target; !at.empty(); at = at.parent_path()) {
    const bool itself = at == target;
    for (const std::string& d : dirs) {
      if (fs::exists(at, ec) && fs::equivalent(at, d, ec)) {
        throw InputError("--out " + out + (itself ? ": is one of the shard folders being merged"
                                                  : ": is inside " + d + ", one of the shard folders being merged") +
                         "; choose a new folder");
      }
    }
    if (is_shard_folder(at)) {
      throw InputError("--out " + out +
                       (itself ? std::string(": is a shard folder") : ": is inside the shard folder " + at.string()) +
                       " (sweep.json has a \"shard\"); choose a new folder");
    }
    if (at == at.root_path()) break;
  }
}

}  // namespace

int merge_command(const MergeOptions& o) {
  // Checked before anything is read or written.
  (void)analysis::metric_index(analysis::metric_names(), o.metric);
  check_output_path(o.out, "--out");
  refuse_shard_output(o.out, o.dirs);
  const OutputFolder folder = claim_output_folder({o.out, "", "sweep"});
  const analysis::SweepTable table = analysis::merge_sweep_dirs(o.dirs);
  // The shards may come from another build: the metric must be one of theirs.
  (void)analysis::metric_index(table.metrics(), o.metric);
  StagedDir staged(folder.path, "--out");  // the merged folder appears whole
  write_output_marker(staged.path(), "sweep");
  analysis::write_sweep_outputs(staged.path(), table);
  std::fputs(analysis::sweep_summary_text(table).c_str(), stdout);
  if (!o.no_plots) analysis::draw_sweep_plots(staged.path(), o.out, table, o.metric, printed_messages());
  staged.publish();
  std::printf("merged %zu folders, %zu rollouts -> %s\n", o.dirs.size(), table.rows.size(), folder.path.c_str());
  return 0;
}

}  // namespace cartpole::cli
