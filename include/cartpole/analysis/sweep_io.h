#pragma once
// The files of a sweep folder, and merging shard folders.
//
//   sweep.csv   one row per rollout in index order (sweep_row.h)
//   sweep.json  {"sweep": what was run (sweep.h describe_sweep),
//                "shard": null, or {"k", "n", "rollouts"} for a shard,
//                "definitions": how the statistics are defined,
//                "controllers": statistics per controller (sweep_summary.h)}
// Both are written atomically (temporary name, then rename). The statistics
// are computed from the rows exactly as sweep.csv stores them, so merging
// the shards 1/N .. N/N gives the bytes of the unsharded sweep.

#include <optional>
#include <string>
#include <vector>

#include "cartpole/analysis/sweep_description.h"
#include "cartpole/analysis/sweep_row.h"
#include "cartpole/analysis/sweep_spec.h"

namespace cartpole::analysis {

struct SweepTable {
  SweepDescription sweep;       // the "sweep" object of sweep.json
  std::vector<SweepRow> rows;   // ascending index
  std::optional<Shard> shard;   // set for a shard's folder

  [[nodiscard]] const std::vector<std::string>& keys() const { return sweep.parameters; }
  [[nodiscard]] const std::vector<std::string>& metrics() const { return sweep.metrics; }
  [[nodiscard]] SweepColumns columns() const { return {keys(), metrics()}; }
  [[nodiscard]] const std::vector<std::string>& controllers() const { return sweep.controllers; }
  [[nodiscard]] const SweepSpec& spec() const { return sweep.spec; }
};

[[nodiscard]] std::string sweep_csv_text(const SweepTable& table);
[[nodiscard]] std::string sweep_json_text(const SweepTable& table);
// One line per controller: counts and settling-time median, p95, worst, CVaR.
[[nodiscard]] std::string sweep_summary_text(const SweepTable& table);
// Creates `dir` and writes sweep.csv and sweep.json. Throws std::runtime_error.
void write_sweep_outputs(const std::string& dir, const SweepTable& table);
// Reads a folder written by write_sweep_outputs. Throws InputError naming the file.
[[nodiscard]] SweepTable read_sweep_dir(const std::string& dir);
// Combines the folders of one sweep's shards. Throws InputError when they
// belong to different sweeps, or when a rollout index is missing (naming the
// missing shards when the folders are shards of one N) or repeated.
[[nodiscard]] SweepTable merge_sweep_dirs(const std::vector<std::string>& dirs);

}  // namespace cartpole::analysis
