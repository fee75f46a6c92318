#include "cartpole/app/compare.h"

#include <nlohmann/json.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "cartpole/app/outside_controllers.h"
#include "cartpole/app/claims_file.h"
#include "cartpole/app/claims_output.h"
#include "cartpole/app/run_plan.h"
#include "cartpole/app/seed_statistics.h"
#include "cartpole/base/atomic_file.h"
#include "cartpole/base/errors.h"
#include "cartpole/app/run_output.h"
#include "cartpole/base/output_folder.h"
#include "cartpole/base/run_folder.h"
#include "cartpole/base/staged_dir.h"
#include "cartpole/sim/metric_table.h"
#include "cartpole/sim/stopped_text.h"
#include "cartpole/sim/trajectory_csv_reader.h"

namespace cartpole {

namespace {

// compare.json and compare.md list the settling time first, then the other
// metrics in the table's order.
std::vector<const char*> compare_metric_keys() {
  std::vector<const char*> keys{metric_key(MetricId::kSettlingTime)};
  for (const MetricInfo& m : metric_table()) {
    if (m.id != MetricId::kSettlingTime) keys.push_back(m.key);
  }
  return keys;
}

// compare.json's record of one seed of a run.
nlohmann::ordered_json seed_entry(const RunOutcome& run, std::size_t k, const std::string& dir) {
  return {{"seed", k},
          {"disturbance_seed", run.scenario.disturbance_seed},
          {"sensor_seed", run.scenario.sensor.seed},
          {"dir", dir},
          {"status", run.summary["status"]},
          {"stopped_at", run.result.stopped_at ? nlohmann::ordered_json(*run.result.stopped_at)
                                               : nlohmann::ordered_json(nullptr)},
          {"metrics", run.summary["metrics"]}};
}

// A run's record for the statistics and the claims; the Delta RMS (read back
// from its trajectory.csv) only where claims are judged.
ClaimSeed record(const RunOutcome& run, const std::string& run_dir, bool with_delta) {
  return with_delta ? claim_seed(run, run_file_path(run_dir, RunFile::kTrajectory)) : claim_seed(run);
}

// The same order as metric ids.
std::vector<MetricId> compare_metric_order() {
  std::vector<MetricId> ids;
  for (const char* key : compare_metric_keys()) ids.push_back(find_metric(key)->id);
  return ids;
}

std::string run_dir_name(const std::string& label, const std::string& plant) { return label + "-" + plant; }

// max |a - b| of theta, x and u over the rows both trajectory.csv files
// have, read a block at a time in lockstep; null for a column either lacks.
struct ColumnDifferences {
  static constexpr Column kColumns[] = {Column::kTheta, Column::kX, Column::kU};
  double worst[3] = {0.0, 0.0, 0.0};
  bool missing[3] = {false, false, false};

  [[nodiscard]] nlohmann::ordered_json of(Column c) const {
    for (std::size_t i = 0; i < 3; ++i) {
      if (kColumns[i] == c) return missing[i] ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(worst[i]);
    }
    return nullptr;
  }
};

ColumnDifferences column_differences(const std::string& csv_a, const std::string& csv_b) {
  ColumnDifferences out;
  read_in_lockstep(csv_a, csv_b, [&out](const Trajectory& a, const Trajectory& b, std::size_t n) {
    for (std::size_t i = 0; i < 3; ++i) {
      const Column c = ColumnDifferences::kColumns[i];
      for (std::size_t k = 0; k < n; ++k) {
        const double d = a.get(k, c) - b.get(k, c);
        out.missing[i] = out.missing[i] || std::isnan(d);
        out.worst[i] = std::max(out.worst[i], std::abs(d));
      }
    }
  });
  return out;
}

std::string format_value(const nlohmann::ordered_json& v) {
  if (v.is_null()) return "—";
  if (v.is_string()) return v.get<std::string>();
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", v.get<double>());
  return text;
}

std::string trajectory_path(const std::string& out_dir, const std::string& label, const RunOutcome& run) {
  return run_file_path(out_dir + "/" + run_dir_name(label, run.scenario.plant.name), RunFile::kTrajectory);
}

}  // namespace

nlohmann::ordered_json run_divergence(const std::string& label, const RunOutcome& reference,
                                      const std::string& reference_csv, const RunOutcome& engine,
                                      const std::string& engine_csv) {
  nlohmann::ordered_json d;
  d["controller"] = label;
  d["reference_plant"] = reference.scenario.plant.name;
  d["engine_plant"] = engine.scenario.plant.name;
  const ColumnDifferences diff = column_differences(reference_csv, engine_csv);
  d["max_abs_theta_diff"] = diff.of(Column::kTheta);
  d["max_abs_x_diff"] = diff.of(Column::kX);
  d["max_abs_u_diff"] = diff.of(Column::kU);
  nlohmann::ordered_json deltas;
  const auto& ma = reference.summary["metrics"];
  const auto& mb = engine.summary["metrics"];
  for (const char* key : compare_metric_keys()) {
    deltas[key] = ma[key].is_number() && mb[key].is_number()
                      ? nlohmann::ordered_json(mb[key].get<double>() - ma[key].get<double>())
                      : nlohmann::ordered_json(nullptr);
  }
  d["metric_deltas"] = deltas;
  return d;
}

CompareResult run_compare(const CompareSpec& spec) {
  if (spec.base.scenario.registry == nullptr) throw std::logic_error("run_compare: spec.base is not compiled");
  CompareResult out;
  nlohmann::ordered_json& doc = out.document;
  doc["scenario"] = spec.scenario_path;
  doc["seed"] = spec.base.scenario.disturbance_seed;
  doc["controllers"] = nlohmann::ordered_json::array();
  doc["plants"] = nlohmann::ordered_json::array();
  for (const CompareController& c : spec.controllers) doc["controllers"].push_back(c.label);
  for (const std::string& p : spec.plants) doc["plants"].push_back(p);
  doc["runs"] = nlohmann::ordered_json::array();
  doc["divergence"] = nlohmann::ordered_json::array();

  for (std::size_t i = 0; i < spec.controllers.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (spec.controllers[i].label == spec.controllers[j].label) {
        throw InputError("--controllers: " + spec.controllers[i].label + " is listed twice");
      }
    }
  }
  for (std::size_t i = 0; i < spec.plants.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (spec.plants[i] == spec.plants[j]) {
        throw InputError("--plants: " + spec.plants[i] + " is listed twice");
      }
    }
  }
  if (spec.controllers.empty() || spec.plants.empty()) {
    throw InputError("--controllers and --plants need at least one name each");
  }
  if (spec.seeds < 1 || spec.seeds > kMaxSeeds) {
    throw InputError("--seeds = " + std::to_string(spec.seeds) + ": must be in [1, " + std::to_string(kMaxSeeds) + "]");
  }
  if (spec.claims) {
    std::vector<std::string> labels;
    for (const CompareController& c : spec.controllers) labels.push_back(c.label);
    check_claims_against(*spec.claims, labels, spec.plants);
  }
  if (spec.seeds > 1) doc["seeds"] = spec.seeds;
  // Every pair and seed compiled before any folder exists: a bad name or gain fails here.
  const RunPlan& base = spec.base;
  std::vector<std::vector<RunPlan>> plans;  // per pair, per seed
  for (const CompareController& c : spec.controllers) {
    for (const std::string& p : spec.plants) {
      Scenario s = c.outside ? with_controllers(base.scenario, {*c.outside}) : base.scenario;
      s.select_controller(c.name, "--controllers");
      s.select_plant(p, "--plants");
      plans.emplace_back();
      for (std::size_t k = 0; k < spec.seeds; ++k) plans.back().push_back(compile(base, with_seed(s, k), spec.scenario_path));
    }
  }
  const std::size_t all_runs = spec.controllers.size() * spec.plants.size() * spec.seeds;
  std::size_t done = 0;
  std::filesystem::create_directories(spec.out_dir);
  write_output_marker(spec.out_dir, "compare");
  std::size_t next = 0;
  for (const CompareController& c : spec.controllers) {
    if (out.interrupted) break;
    for (const std::string& p : spec.plants) {
      const std::vector<RunPlan>& seeded = plans[next++];
      const RunPlan& plan = seeded.front();
      if (spec.stop != nullptr && spec.stop->load()) {
        out.interrupted = true;
        break;
      }
      const std::string dir = run_dir_name(c.label, p);
      // The rows stream into the run's folder, published whole (staged_dir.h).
      StagedDir staged(spec.out_dir + "/" + dir, "--out");
      RunOutcome run = run_plan_into(plan, staged.path(), spec.stop);
      staged.publish();
      out.interrupted = run.result.status == RolloutStatus::kInterrupted;
      if (spec.on_run) spec.on_run(++done, all_runs);
      out.all_ok = out.all_ok && run.result.status == RolloutStatus::kOk;
      const bool with_delta = spec.claims.has_value();
      out.seeds.push_back({record(run, spec.out_dir + "/" + dir, with_delta)});
      nlohmann::ordered_json entry = {{"controller", c.label},
                                      {"plant", p},
                                      {"dir", dir},
                                      {"status", run.summary["status"]},
                                      {"stopped_at", run.result.stopped_at ? nlohmann::ordered_json(*run.result.stopped_at)
                                                                           : nlohmann::ordered_json(nullptr)},
                                      {"metrics", run.summary["metrics"]}};
      out.runs.push_back(std::move(run));
      // The other seeds of the same pair: their folders under seeds/<k>/, their records beside seed 0's.
      nlohmann::ordered_json seed_entries = nlohmann::ordered_json::array();
      if (spec.seeds > 1) seed_entries.push_back(seed_entry(out.runs.back(), 0, dir));
      for (std::size_t k = 1; k < spec.seeds && !out.interrupted; ++k) {
        if (spec.stop != nullptr && spec.stop->load()) {
          out.interrupted = true;
          break;
        }
        const std::string seed_dir = seed_folder(k) + "/" + dir;
        std::filesystem::create_directories(spec.out_dir + "/" + seed_folder(k));
        StagedDir staged_seed(spec.out_dir + "/" + seed_dir, "--out");
        const RunOutcome seed_run = run_plan_into(seeded[k], staged_seed.path(), spec.stop);
        staged_seed.publish();
        out.interrupted = seed_run.result.status == RolloutStatus::kInterrupted;
        if (spec.on_run) spec.on_run(++done, all_runs);
        out.seeds.back().push_back(record(seed_run, spec.out_dir + "/" + seed_dir, with_delta));
        seed_entries.push_back(seed_entry(seed_run, k, seed_dir));
      }
      if (spec.seeds > 1) {
        entry["seeds"] = std::move(seed_entries);
        entry["statistics"] = seed_statistics_json(out.seeds.back());
      }
      doc["runs"].push_back(std::move(entry));
      if (out.interrupted) break;
    }
    if (out.interrupted) break;
    // Model vs engine: every other plant against the ground-truth plant
    // (the registry marks it) when one is listed, else against the last.
    const std::size_t first = out.runs.size() - spec.plants.size();
    std::size_t engine = out.runs.size() - 1;
    for (std::size_t i = 0; i < spec.plants.size(); ++i) {
      if (base.scenario.registry->plants.at(spec.plants[i], "--plants").ground_truth) engine = first + i;
    }
    for (std::size_t i = first; i < out.runs.size(); ++i) {
      if (i == engine) continue;
      doc["divergence"].push_back(run_divergence(c.label, out.runs[i], trajectory_path(spec.out_dir, c.label, out.runs[i]),
                                                 out.runs[engine],
                                                 trajectory_path(spec.out_dir, c.label, out.runs[engine])));
    }
  }
  if (out.interrupted) doc["status"] = "interrupted";
  std::string extra;  // compare.md's sections beyond compare_markdown(doc)
  if (spec.seeds > 1 && !out.interrupted) {
    std::vector<std::string> columns;
    for (const auto& run : doc["runs"]) {
      columns.push_back(run["controller"].get<std::string>() + " / " + run["plant"].get<std::string>());
    }
    extra += "\n## Over " + std::to_string(spec.seeds) + " seeds\n\n" + seed_statistics_note(spec.seeds) + "\n\n" +
             seed_statistics_markdown(columns, out.seeds, compare_metric_order());
  }
  if (spec.claims && !out.interrupted) {
    ClaimEvidence evidence;
    evidence.plants = spec.plants;
    evidence.estimation_floor = estimation_floor(base.scenario);
    for (std::size_t i = 0; i < out.runs.size(); ++i) {
      evidence.runs.push_back({doc["runs"][i]["controller"].get<std::string>(), out.runs[i].scenario.plant.name, out.seeds[i]});
    }
    out.claims = evaluate_claims(*spec.claims, evidence);
    doc["claims"] = claims_json(*spec.claims, out.claims);
    extra += "\n" + claims_markdown(*spec.claims, out.claims, [](const std::string& p) { return p + " plant"; });
  }
  write_file_atomically(spec.out_dir + "/compare.json", doc.dump(2) + "\n");
  write_file_atomically(spec.out_dir + "/compare.md", compare_markdown(doc) + extra);
  return out;
}

std::string compare_markdown(const nlohmann::ordered_json& doc) {
  std::ostringstream md;
  md << "# Comparison: " << doc["scenario"].get<std::string>() << " (seed " << doc["seed"] << ")\n\n";
  md << "## Metrics\n\n| metric |";
  for (const auto& run : doc["runs"]) {
    md << ' ' << run["controller"].get<std::string>() << " / " << run["plant"].get<std::string>() << " |";
  }
  md << "\n|---|";
  for (std::size_t i = 0; i < doc["runs"].size(); ++i) md << "---|";
  md << "\n| status |";
  for (const auto& run : doc["runs"]) md << ' ' << run["status"].get<std::string>() << " |";
  md << '\n';
  for (const char* key : compare_metric_keys()) {
    md << "| " << key << " |";
    for (const auto& run : doc["runs"]) {
      // A stopped run's metrics cover only what it ran: never beside a completed run's.
      const bool stopped = run["status"] != "ok" && run["stopped_at"].is_number();
      md << ' ' << (stopped ? stopped_text(run["status"].get<std::string>(), run["stopped_at"].get<double>())
                            : format_value(run["metrics"][key]))
         << " |";
    }
    md << '\n';
  }
  md << "\n## Model vs engine\n\n"
        "| controller | model | engine | max abs theta diff [rad] | max abs x diff [m] | max abs u diff [N] | "
        "settling delta [s] | "
     << metric_key(MetricId::kIae) << " delta | " << metric_key(MetricId::kRmsE1Tail) << " delta | "
     << metric_key(MetricId::kUEnergy) << " delta |\n"
        "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& d : doc["divergence"]) {
    md << "| " << d["controller"].get<std::string>() << " | " << d["reference_plant"].get<std::string>()
       << " | " << d["engine_plant"].get<std::string>() << " | " << format_value(d["max_abs_theta_diff"])
       << " | " << format_value(d["max_abs_x_diff"]) << " | " << format_value(d["max_abs_u_diff"]) << " | "
       << format_value(d["metric_deltas"][metric_key(MetricId::kSettlingTime)]) << " | "
       << format_value(d["metric_deltas"][metric_key(MetricId::kIae)]) << " | "
       << format_value(d["metric_deltas"][metric_key(MetricId::kRmsE1Tail)]) << " | "
       << format_value(d["metric_deltas"][metric_key(MetricId::kUEnergy)]) << " |\n";
  }
  md << "\nDeltas are engine minus model. The paper plant has no cart, so x is compared only between plants "
        "that have one.\n";
  return md.str();
}

}  // namespace cartpole
