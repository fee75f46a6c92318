#include "cartpole/analysis/sweep_io.h"

#include <nlohmann/json.hpp>
#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "cartpole/analysis/sweep_summary.h"
#include "cartpole/app/json_text.h"
#include "cartpole/base/atomic_file.h"
#include "cartpole/base/errors.h"
#include "cartpole/sim/metric_table.h"

namespace cartpole::analysis {

std::string sweep_csv_text(const SweepTable& table) {
  std::string text = sweep_csv_header(table.columns()) + "\n";
  for (const SweepRow& row : table.rows) text += sweep_csv_line(row) + "\n";
  return text;
}

std::string sweep_json_text(const SweepTable& table) {
  nlohmann::ordered_json j;
  j["sweep"] = to_json(table.sweep);
  if (table.shard) {
    j["shard"] = {{"k", table.shard->k}, {"n", table.shard->n}, {"rollouts", table.rows.size()}};
  } else {
    j["shard"] = nullptr;
  }
  j["definitions"] = sweep_definitions();
  j["controllers"] = summarize_sweep(table.rows, table.metrics(), table.controllers());
  return j.dump(2) + "\n";
}

std::string sweep_summary_text(const SweepTable& table) {
  const nlohmann::ordered_json summary = summarize_sweep(table.rows, table.metrics(), table.controllers());
  const auto stat = [](const nlohmann::ordered_json& s, const char* key) {
    if (!s.contains(key) || s[key].is_null()) return std::string("-");
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", s[key].get<double>());
    return std::string(text);
  };
  std::string out;
  for (const auto& [controller, s] : summary.items()) {
    const auto& st = s["metrics"][metric_key(MetricId::kSettlingTime)];
    char line[512];
    std::snprintf(line, sizeof line,
                  "%-10s %zu rollouts, %zu ok, %zu diverged, %zu track_limit, %zu invalid; completed %s, settled %s; "
                  "settling median %s s, p95 %s s, worst %s s, CVaR0.9 %s s\n",
                  controller.c_str(), s["count"].get<std::size_t>(), s["ok"].get<std::size_t>(),
                  s["diverged"].get<std::size_t>(), s["track_limit"].get<std::size_t>(), s["invalid"].get<std::size_t>(),
                  stat(s, "completed_rate").c_str(), stat(s, "settled_rate").c_str(), stat(st, "median").c_str(),
                  stat(st, "p95").c_str(), stat(st, "worst").c_str(), stat(s, "settling_time_cvar_0.9").c_str());
    out += line;
  }
  return out;
}

void write_sweep_outputs(const std::string& dir, const SweepTable& table) {
  std::filesystem::create_directories(dir);
  write_file_atomically(dir + "/sweep.csv", sweep_csv_text(table));
  write_file_atomically(dir + "/sweep.json", sweep_json_text(table));
}

SweepTable read_sweep_dir(const std::string& dir) {
  const std::string json_path = dir + "/sweep.json";
  const std::string csv_path = dir + "/sweep.csv";
  SweepTable table;
  nlohmann::ordered_json j;
  try {
    j = parse_ordered_json(read_file(json_path));
    table.sweep = sweep_description_from_json(j.at("sweep"), "sweep.json");
    if (!j.at("shard").is_null()) {
      table.shard = Shard{j.at("shard").at("k").get<std::size_t>(), j.at("shard").at("n").get<std::size_t>()};
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(json_path + ": not a sweep.json: " + e.what());
  }
  const std::string text = read_file(csv_path, kMaxDataInputBytes);
  std::size_t line_no = 0;
  std::size_t start = 0;
  SweepColumns columns;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string_view line(text.data() + start, end - start);
    const std::string where = csv_path + ":" + std::to_string(++line_no);
    if (line_no == 1) {
      columns = parse_sweep_csv_header(line, where);
      if (columns.keys != table.keys() || columns.metrics != table.metrics()) {
        throw InputError(where + ": the columns differ from those sweep.json names");
      }
    } else if (!line.empty()) {
      table.rows.push_back(parse_sweep_csv_line(line, columns, where));
    }
    start = end + 1;
  }
  if (line_no == 0) throw InputError(csv_path + ": empty file");
  return table;
}

namespace {

// "shard 3/4 is missing: " when every folder is a shard of the same N and
// some K has none (so a failed array task is named, not only its rollouts);
// empty otherwise.
std::string missing_shards_text(const std::vector<std::optional<Shard>>& parts) {
  if (parts.empty() || !parts[0]) return "";
  const std::size_t n = parts[0]->n;
  std::vector<char> seen(n, 0);
  for (const std::optional<Shard>& s : parts) {
    if (!s || s->n != n) return "";
    seen[s->k - 1] = 1;
  }
  std::string list;
  std::size_t count = 0;
  for (std::size_t k = 1; k <= n; ++k) {
    if (seen[k - 1]) continue;
    list += (count++ ? ", " : "") + std::to_string(k) + "/" + std::to_string(n);
  }
  if (count == 0) return "";
  return (count == 1 ? "shard " + list + " is missing (rerun it with --shard " + list + "): "
                     : "shards " + list + " are missing: ");
}

}  // namespace

SweepTable merge_sweep_dirs(const std::vector<std::string>& dirs) {
  if (dirs.empty()) throw InputError("merge: give at least one sweep folder");
  SweepTable merged;
  std::vector<std::optional<Shard>> shards;
  for (std::size_t d = 0; d < dirs.size(); ++d) {
    SweepTable part = read_sweep_dir(dirs[d]);
    shards.push_back(part.shard);
    if (d == 0) {
      merged.sweep = part.sweep;
    } else if (part.sweep != merged.sweep) {
      throw InputError("merge: " + dirs[d] + " is from a different sweep than " + dirs[0] +
                       " (their \"sweep\" objects in sweep.json differ)");
    }
    for (SweepRow& row : part.rows) merged.rows.push_back(std::move(row));
  }
  std::sort(merged.rows.begin(), merged.rows.end(),
            [](const SweepRow& a, const SweepRow& b) { return a.index < b.index; });
  const std::size_t total = merged.sweep.rollouts;
  std::vector<std::size_t> missing;
  std::size_t expect = 0;
  for (const SweepRow& row : merged.rows) {
    if (row.index < expect) throw InputError("merge: rollout " + std::to_string(row.index) + " appears twice");
    if (row.index >= total) {
      throw InputError("merge: rollout " + std::to_string(row.index) + " is beyond the sweep's " +
                       std::to_string(total) + " rollouts");
    }
    for (; expect < row.index; ++expect) missing.push_back(expect);
    expect = row.index + 1;
  }
  for (; expect < total; ++expect) missing.push_back(expect);
  if (!missing.empty()) {
    std::string list;
    for (std::size_t i = 0; i < missing.size() && i < 8; ++i) list += (i ? ", " : "") + std::to_string(missing[i]);
    if (missing.size() > 8) list += ", ...";
    throw InputError("merge: " + missing_shards_text(shards) + std::to_string(missing.size()) + " of " + std::to_string(total) +
                     " rollouts are missing (" + list + "): is a shard folder left out?");
  }
  return merged;
}

}  // namespace cartpole::analysis
