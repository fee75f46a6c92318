#include "cartpole/app/compare.h"

#include <nlohmann/json.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "cartpole/app/claims_file.h"
#include "cartpole/app/claims_output.h"
#include "cartpole/app/outside_controllers.h"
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

std::string run_dir_name(const std::string& label, const std::string& plant) { return label + "-" + plant; }

// A run's record for the statistics and the claims; the Delta RMS (read back
// from its trajectory.csv) only where claims are judged.
ClaimSeed record(const RunOutcome& run, const std::string& run_dir, bool with_delta) {
  return with_delta ? claim_seed(run, run_file_path(run_dir, RunFile::kTrajectory)) : claim_seed(run);
}

// max |a - b| of theta, x and u over the rows both trajectory.csv files
// have, read a block at a time in lockstep; none for a column either lacks.
struct ColumnDifferences {
  static constexpr Column kColumns[] = {Column::kTheta, Column::kX, Column::kU};
  double worst[3] = {0.0, 0.0, 0.0};
  bool missing[3] = {false, false, false};

  [[nodiscard]] std::optional<double> of(Column c) const {
    for (std::size_t i = 0; i < 3; ++i) {
      if (kColumns[i] == c) return missing[i] ? std::nullopt : std::optional<double>(worst[i]);
    }
    return std::nullopt;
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

nlohmann::ordered_json optional_number(const std::optional<double>& v) {
  return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr);
}

std::string format_value(const std::optional<double>& v) {
  if (!v) return "—";
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", *v);
  return text;
}

std::string trajectory_path(const std::string& out_dir, const std::string& run_dir) {
  return run_file_path(out_dir + "/" + run_dir, RunFile::kTrajectory);
}

// compare.json's record of how a run (or one seed of it) ended and its metrics.
nlohmann::ordered_json outcome_entry(const RunOutcome& run) {
  return {{"status", std::string(to_string(run.result.status))},
          {"stopped_at", optional_number(run.result.stopped_at)},
          {"metrics", metrics_json(run)}};
}

}  // namespace

std::vector<MetricId> compare_metric_order() {
  std::vector<MetricId> ids{MetricId::kSettlingTime};
  for (const MetricInfo& m : metric_table()) {
    if (m.id != MetricId::kSettlingTime) ids.push_back(m.id);
  }
  return ids;
}

RunDivergence run_divergence(const std::string& label, const RunOutcome& reference, const std::string& reference_csv,
                             const RunOutcome& engine, const std::string& engine_csv) {
  RunDivergence d;
  d.controller = label;
  d.reference_plant = reference.scenario.plant.name;
  d.engine_plant = engine.scenario.plant.name;
  const ColumnDifferences diff = column_differences(reference_csv, engine_csv);
  d.max_abs_theta_diff = diff.of(Column::kTheta);
  d.max_abs_x_diff = diff.of(Column::kX);
  d.max_abs_u_diff = diff.of(Column::kU);
  const RecordedMetrics ma(reference.metrics);
  const RecordedMetrics mb(engine.metrics);
  for (const MetricInfo& m : metric_table()) {
    if (ma[m.id] && mb[m.id]) d.metric_deltas.set(m.id, *mb[m.id] - *ma[m.id]);
  }
  return d;
}

void check_compare_spec(const CompareSpec& spec) {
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
}

CompareResult run_compare(const CompareSpec& spec) {
  if (spec.base.scenario.registry == nullptr) throw std::logic_error("run_compare: spec.base is not compiled");
  CompareResult out;
  check_compare_spec(spec);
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
  const bool with_delta = spec.claims.has_value();
  std::size_t done = 0;
  std::filesystem::create_directories(spec.out_dir);
  write_output_marker(spec.out_dir, "compare");
  std::size_t next = 0;
  for (const CompareController& c : spec.controllers) {
    if (out.interrupted) break;
    for (const std::string& p : spec.plants) {
      const std::vector<RunPlan>& seeded = plans[next++];
      if (spec.stop != nullptr && spec.stop->load()) {
        out.interrupted = true;
        break;
      }
      const std::string dir = run_dir_name(c.label, p);
      // The rows stream into the run's folder, published whole (staged_dir.h).
      StagedDir staged(spec.out_dir + "/" + dir, "--out");
      RunOutcome run = run_plan_into(seeded.front(), staged.path(), spec.stop);
      staged.publish();
      out.interrupted = run.result.status == RolloutStatus::kInterrupted;
      if (spec.on_run) spec.on_run(++done, all_runs);
      out.all_ok = out.all_ok && run.result.status == RolloutStatus::kOk;
      out.seeds.push_back({record(run, spec.out_dir + "/" + dir, with_delta)});
      out.runs.push_back(std::move(run));
      out.labels.push_back(c.label);
      out.run_dirs.push_back(dir);
      out.seed_runs.emplace_back();
      // The other seeds of the same pair: their folders under seeds/<k>/, their records beside seed 0's.
      for (std::size_t k = 1; k < spec.seeds && !out.interrupted; ++k) {
        if (spec.stop != nullptr && spec.stop->load()) {
          out.interrupted = true;
          break;
        }
        const std::string seed_dir = seed_folder(k) + "/" + dir;
        std::filesystem::create_directories(spec.out_dir + "/" + seed_folder(k));
        StagedDir staged_seed(spec.out_dir + "/" + seed_dir, "--out");
        RunOutcome seed_run = run_plan_into(seeded[k], staged_seed.path(), spec.stop);
        staged_seed.publish();
        out.interrupted = seed_run.result.status == RolloutStatus::kInterrupted;
        if (spec.on_run) spec.on_run(++done, all_runs);
        out.seeds.back().push_back(record(seed_run, spec.out_dir + "/" + seed_dir, with_delta));
        out.seed_runs.back().push_back(std::move(seed_run));
      }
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
      out.divergence.push_back(run_divergence(c.label, out.runs[i], trajectory_path(spec.out_dir, out.run_dirs[i]),
                                              out.runs[engine], trajectory_path(spec.out_dir, out.run_dirs[engine])));
    }
  }
  if (spec.claims && !out.interrupted) {
    ClaimEvidence evidence;
    evidence.plants = spec.plants;
    evidence.estimation_floor = estimation_floor(base.scenario);
    for (std::size_t i = 0; i < out.runs.size(); ++i) {
      evidence.runs.push_back({out.labels[i], out.runs[i].scenario.plant.name, out.seeds[i]});
    }
    out.claims = evaluate_claims(*spec.claims, evidence);
  }
  write_file_atomically(spec.out_dir + "/compare.json", compare_json(spec, out).dump(2) + "\n");
  write_file_atomically(spec.out_dir + "/compare.md", compare_markdown(spec, out));
  return out;
}

nlohmann::ordered_json compare_json(const CompareSpec& spec, const CompareResult& result) {
  nlohmann::ordered_json doc;
  doc["scenario"] = spec.scenario_path;
  doc["seed"] = spec.base.scenario.disturbance_seed;
  doc["controllers"] = nlohmann::ordered_json::array();
  for (const CompareController& c : spec.controllers) doc["controllers"].push_back(c.label);
  doc["plants"] = spec.plants;
  doc["runs"] = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < result.runs.size(); ++i) {
    const RunOutcome& run = result.runs[i];
    nlohmann::ordered_json entry = {{"controller", result.labels[i]},
                                    {"plant", run.scenario.plant.name},
                                    {"dir", result.run_dirs[i]}};
    entry.update(outcome_entry(run));
    if (spec.seeds > 1) {
      // Every seed's record, seed 0 (the run itself) first.
      nlohmann::ordered_json seeds = nlohmann::ordered_json::array();
      for (std::size_t k = 0; k <= result.seed_runs[i].size(); ++k) {
        const RunOutcome& seed_run = k == 0 ? run : result.seed_runs[i][k - 1];
        nlohmann::ordered_json one = {{"seed", k},
                                      {"disturbance_seed", seed_run.scenario.disturbance_seed},
                                      {"sensor_seed", seed_run.scenario.sensor.seed},
                                      {"dir", k == 0 ? result.run_dirs[i] : seed_folder(k) + "/" + result.run_dirs[i]}};
        one.update(outcome_entry(seed_run));
        seeds.push_back(std::move(one));
      }
      entry["seeds"] = std::move(seeds);
      entry["statistics"] = seed_statistics_json(result.seeds[i]);
    }
    doc["runs"].push_back(std::move(entry));
  }
  doc["divergence"] = nlohmann::ordered_json::array();
  for (const RunDivergence& d : result.divergence) {
    nlohmann::ordered_json deltas;
    for (const MetricId id : compare_metric_order()) deltas[metric_key(id)] = optional_number(d.metric_deltas[id]);
    doc["divergence"].push_back({{"controller", d.controller},
                                 {"reference_plant", d.reference_plant},
                                 {"engine_plant", d.engine_plant},
                                 {"max_abs_theta_diff", optional_number(d.max_abs_theta_diff)},
                                 {"max_abs_x_diff", optional_number(d.max_abs_x_diff)},
                                 {"max_abs_u_diff", optional_number(d.max_abs_u_diff)},
                                 {"metric_deltas", deltas}});
  }
  if (spec.seeds > 1) doc["seeds"] = spec.seeds;
  if (result.interrupted) doc["status"] = "interrupted";
  if (spec.claims && !result.interrupted) doc["claims"] = claims_json(*spec.claims, result.claims);
  return doc;
}

std::string compare_markdown(const CompareSpec& spec, const CompareResult& result) {
  std::ostringstream md;
  md << "# Comparison: " << spec.scenario_path << " (seed " << spec.base.scenario.disturbance_seed << ")\n\n";
  md << "## Metrics\n\n| metric |";
  std::vector<std::string> columns;
  for (std::size_t i = 0; i < result.runs.size(); ++i) {
    columns.push_back(result.labels[i] + " / " + result.runs[i].scenario.plant.name);
    md << ' ' << columns.back() << " |";
  }
  md << "\n|---|";
  for (std::size_t i = 0; i < result.runs.size(); ++i) md << "---|";
  md << "\n| status |";
  for (const RunOutcome& run : result.runs) md << ' ' << to_string(run.result.status) << " |";
  md << '\n';
  for (const MetricId id : compare_metric_order()) {
    md << "| " << metric_key(id) << " |";
    for (const RunOutcome& run : result.runs) {
      // A stopped run's metrics cover only what it ran: never beside a completed run's.
      const RolloutResult& r = run.result;
      const bool stopped = r.status != RolloutStatus::kOk && r.stopped_at.has_value();
      md << ' ' << (stopped ? stopped_text(std::string(to_string(r.status)), *r.stopped_at)
                            : format_value(RecordedMetrics(run.metrics)[id]))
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
  for (const RunDivergence& d : result.divergence) {
    md << "| " << d.controller << " | " << d.reference_plant << " | " << d.engine_plant << " | "
       << format_value(d.max_abs_theta_diff) << " | " << format_value(d.max_abs_x_diff) << " | "
       << format_value(d.max_abs_u_diff) << " | " << format_value(d.metric_deltas[MetricId::kSettlingTime]) << " | "
       << format_value(d.metric_deltas[MetricId::kIae]) << " | " << format_value(d.metric_deltas[MetricId::kRmsE1Tail])
       << " | " << format_value(d.metric_deltas[MetricId::kUEnergy]) << " |\n";
  }
  md << "\nDeltas are engine minus model. The paper plant has no cart, so x is compared only between plants "
        "that have one.\n";
  if (spec.seeds > 1 && !result.interrupted) {
    md << "\n## Over " << spec.seeds << " seeds\n\n"
       << seed_statistics_note(spec.seeds) << "\n\n"
       << seed_statistics_markdown(columns, result.seeds, compare_metric_order());
  }
  if (spec.claims && !result.interrupted) {
    md << "\n" << claims_markdown(claims_section(*spec.claims, result.claims), [](const std::string& p) { return p + " plant"; });
  }
  return md.str();
}

}  // namespace cartpole
